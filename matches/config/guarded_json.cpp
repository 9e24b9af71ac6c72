#include "matches/config/guarded_json.h"

#include <algorithm>
#include <utility>
#include <vector>

namespace mslsim {
namespace {

using nlohmann::json;

// Where a byte offset lies: "line L column C" (both from 1).
std::string line_and_column(std::string_view text, std::size_t byte) {
  byte = std::min(byte, text.size());
  const auto head = text.substr(0, byte);
  const std::size_t line = 1 + static_cast<std::size_t>(std::count(head.begin(), head.end(), '\n'));
  const std::size_t eol = head.rfind('\n');
  const std::size_t column = byte - (eol == std::string_view::npos ? 0 : eol + 1) + 1;
  return "line " + std::to_string(line) + " column " + std::to_string(column);
}

// A DOM builder for nlohmann's SAX parser (which is iterative, so the parse itself never recurses):
// the same tree as json::parse, refusing what the reader's contract refuses as it goes.
class GuardedBuilder {
 public:
  GuardedBuilder(std::string_view text, std::string_view source, std::size_t max_depth,
                 const JsonElementFn* element = nullptr)
      : text_(text), source_(source), max_depth_(max_depth), element_(element) {}

  json take() { return std::move(root_); }
  JsonArrayRead array_read() const { return {truncated_, elements_}; }

  bool null() { return value(nullptr); }
  bool boolean(bool v) { return value(v); }
  bool number_integer(json::number_integer_t v) { return value(v); }
  bool number_unsigned(json::number_unsigned_t v) { return value(v); }
  bool number_float(json::number_float_t v, const json::string_t&) { return value(v); }
  bool string(json::string_t& v) { return value(std::move(v)); }
  bool binary(json::binary_t& v) { return value(json::binary(std::move(v))); }
  bool start_object(std::size_t) { return open(json::object()); }
  bool start_array(std::size_t) { return open(json::array()); }
  bool end_object() { return close(); }
  bool end_array() { return close(); }

  bool key(json::string_t& k) {
    json& object = *stack_.back();
    if (object.contains(k))
      fail("duplicate key '" + k + "' " +
           (path_.size() <= 1 ? std::string("at the top level") : "in '" + path() + "'"));
    pending_key_ = k;
    slot_ = &object[std::move(k)];
    return true;
  }

  bool parse_error(std::size_t position, const std::string& token,
                   const nlohmann::detail::exception& e) {
    // An array read element by element and cut off after whole elements: they are kept.
    // (nlohmann counts the end of the input as a character read: a cut is past the last byte.)
    if (element_ && elements_ > 0 &&
        text_.find_first_not_of(" \t\r\n", position == 0 ? 0 : position - 1) ==
            std::string_view::npos) {
      truncated_ = true;
      return false;
    }
    const std::string at = line_and_column(text_, position == 0 ? 0 : position - 1);
    if (e.id == 406)  // nlohmann's number overflow
      fail("the number '" + token + "' at " + at +
           " does not fit a double (NaN and infinity are not JSON)");
    std::string what = e.what();
    if (auto p = what.find("syntax error"); p != std::string::npos) what = what.substr(p);
    fail(text_.empty() ? "malformed JSON: empty, no value"
                       : "malformed JSON at " + at + ": " + what);
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw InputError(std::string(source_) + ": " + what);
  }

  // The key path of the innermost open container: "teams.home", "rows[3].params"; a long one
  // keeps its first segments and says how deep it goes.
  std::string path() const {
    constexpr std::size_t kShown = 8;  // segments shown before "..."
    std::string out;
    for (std::size_t i = 1; i < path_.size() && i <= kShown; ++i) out += path_[i];
    if (path_.size() > kShown + 1) out += "... (" + std::to_string(path_.size() - 1) + " levels)";
    return out.empty() ? out : (out.front() == '.' ? out.substr(1) : out);
  }

  // Where a new value goes: the root, the end of the open array, or the open object's slot.
  json* place(json&& v, std::string& segment) {
    if (stack_.empty()) {
      root_ = std::move(v);
      return &root_;
    }
    json& parent = *stack_.back();
    if (parent.is_array()) {
      segment.assign(1, '[').append(std::to_string(parent.size())).push_back(']');
      parent.push_back(std::move(v));
      return &parent.back();
    }
    segment = "." + pending_key_;
    *slot_ = std::move(v);
    return slot_;
  }

  bool value(json&& v) {
    if (element_ && stack_.empty()) fail("not a JSON array");
    std::string segment;
    place(std::move(v), segment);
    if (element_ && stack_.size() == 1) hand_over();
    return true;
  }

  // The top array's last element, complete: given to the caller and dropped.
  void hand_over() {
    json& top = *stack_.front();
    (*element_)(std::move(top.back()), elements_++);
    top.erase(top.size() - 1);
  }

  bool open(json&& container) {
    if (element_ && stack_.empty() && !container.is_array()) fail("not a JSON array");
    if (stack_.size() >= max_depth_) {
      // Named where the refused container would stand: the open one's path and its own slot.
      if (!stack_.empty()) {
        const json& parent = *stack_.back();
        std::string segment(1, parent.is_array() ? '[' : '.');
        segment += parent.is_array() ? std::to_string(parent.size()) + "]" : pending_key_;
        path_.push_back(std::move(segment));
      }
      fail("nested deeper than " + std::to_string(max_depth_) + " levels" +
           (path().empty() ? std::string() : " (at '" + path() + "')"));
    }
    std::string segment;
    json* node = place(std::move(container), segment);
    stack_.push_back(node);
    path_.push_back(std::move(segment));
    return true;
  }

  bool close() {
    stack_.pop_back();
    path_.pop_back();
    if (element_ && stack_.size() == 1) hand_over();
    return true;
  }

  std::string_view text_, source_;
  std::size_t max_depth_;
  json root_;
  std::vector<json*> stack_;       // the open containers, outermost first
  std::vector<std::string> path_;  // each open container's segment of the key path
  std::string pending_key_;
  json* slot_ = nullptr;          // the open object's member that the next value fills
  const JsonElementFn* element_;  // reading an array element by element (nullptr: a whole tree)
  std::size_t elements_ = 0;
  bool truncated_ = false;
};

}  // namespace

json read_guarded_json(std::string_view text, std::string_view source,
                       const JsonReadOptions& options) {
  GuardedBuilder builder(text, source, options.max_depth);
  json::sax_parse(text, &builder, json::input_format_t::json, /*strict=*/true, options.comments);
  return builder.take();
}

JsonArrayRead read_guarded_json_array(std::string_view text, std::string_view source,
                                      const JsonElementFn& element,
                                      const JsonReadOptions& options) {
  GuardedBuilder builder(text, source, options.max_depth, &element);
  json::sax_parse(text, &builder, json::input_format_t::json, /*strict=*/true, options.comments);
  return builder.array_read();
}

bool is_guarded_json(std::string_view text, const JsonReadOptions& options) {
  try {
    read_guarded_json(text, "", options);
    return true;
  } catch (const InputError&) {
    return false;
  }
}

}  // namespace mslsim
