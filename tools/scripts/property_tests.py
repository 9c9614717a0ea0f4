#!/usr/bin/env python3
"""The GoogleTest filter of the property tests among test sources: the TEST, TEST_F and TEST_P bodies
that draw seeded random samples (test::testSeed() or test::testSamples()). tests/CMakeLists.txt labels
them `property` and the rest `unit` (docs/testing.md).

    property_tests.py SOURCE...    prints e.g. "Opw.RoundTrips:*/Arm.Random/*" (empty: none)
    property_tests.py --self-test
"""
import re
import sys

TEST_HEAD = re.compile(r"^(TEST|TEST_F|TEST_P)\(\s*(\w+)\s*,\s*(\w+)\s*\)", re.M)
RANDOM = re.compile(r"\btest(Seed|Samples)\s*\(")


def property_patterns(text):
    heads = list(TEST_HEAD.finditer(text))
    found = []
    for k, m in enumerate(heads):
        body = text[m.end():heads[k + 1].start() if k + 1 < len(heads) else len(text)]
        if RANDOM.search(body):
            kind, suite, name = m.groups()
            # A parameterised test is named PREFIX/Suite.Name/PARAM; a fixture's as a plain test.
            found.append(f"*/{suite}.{name}/*" if kind == "TEST_P" else f"{suite}.{name}")
    return found


def self_test():
    text = ("TEST(A, Plain) {\n  EXPECT_EQ(1, 1);\n}\n"
            "TEST_F(B, Seeded) {\n  std::mt19937 rng(test::testSeed());\n}\n"
            "TEST_P(C, Sampled) {\n  const int n = test::testSamples(10);\n}\n")
    ok = property_patterns(text) == ["B.Seeded", "*/C.Sampled/*"]
    print(("ok     " if ok else "FAILED ") + "seeded TEST_F and sampled TEST_P found, a plain TEST not")
    return 0 if ok else 1


def main(argv):
    if argv == ["--self-test"]:
        return self_test()
    patterns = []
    for path in argv:
        with open(path, encoding="utf-8") as f:
            patterns += property_patterns(f.read())
    print(":".join(patterns), end="")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
