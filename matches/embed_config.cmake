# Generates OUTPUT (a .cpp) holding the text of every JSON file in FRAGMENTS (;-list) as
# mslsim::config_fragments(). Run as: cmake -DOUTPUT=.. -DFRAGMENTS=.. -P embed_config.cmake
string(REPLACE "|" ";" FRAGMENTS "${FRAGMENTS}")
set(body "")
set(entries "")
set(i 0)
foreach(f IN LISTS FRAGMENTS)
  file(READ "${f}" text)
  get_filename_component(name "${f}" NAME)
  string(APPEND body "constexpr char kFragment${i}[] = R\"mslsim_json(${text})mslsim_json\";\n")
  string(APPEND entries "    {\"${name}\", kFragment${i}},\n")
  math(EXPR i "${i} + 1")
endforeach()
file(WRITE "${OUTPUT}.tmp" "// Generated from matches/config/*.json by embed_config.cmake. Do not edit.
#include \"matches/config_fragments.h\"

namespace mslsim {
namespace {
${body}
const ConfigFragment kFragments[] = {
${entries}};
}  // namespace

std::span<const ConfigFragment> config_fragments() { return kFragments; }

}  // namespace mslsim
")
file(COPY_FILE "${OUTPUT}.tmp" "${OUTPUT}" ONLY_IF_DIFFERENT)
file(REMOVE "${OUTPUT}.tmp")
