"""A corner selector of one's own in Python (docs/python.md): auto plays what it answers.

Run it with:  tools/run python examples/python_selector.py
"""
import mslsim


def selector(decision):
    """Push when the push ranks clearly above the pass, else pass (ball handling)."""
    return "push" if decision["push_rank"] > 1.2 * decision["pass_rank"] else "pass"


if __name__ == "__main__":
    mine = mslsim.corners(20, seed=1, threads=2, strategy="auto", selector=selector)
    builtin = mslsim.corners(20, seed=1, threads=2, strategy="auto")
    for name, result in (("python selector", mine), ("built-in selector", builtin)):
        s = result["strategies"]["auto"]
        print(f"{name:18s} goals {s['goals']:3d} of {s['episodes']}  chosen {s.get('chosen')}")
