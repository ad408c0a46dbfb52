// Tests of app/exit_status.hpp: only a UsageError is bad input (exit 2); an invalid_argument or a
// logic_error thrown by a broken invariant inside ppfxt is an internal error (exit 3).
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "app/exit_status.hpp"

namespace ppfxt::app {
namespace {

TEST(ExitStatus, OnlyAUsageErrorIsBadInput) {
  EXPECT_EQ(exit_code_of(UsageError("--p: must satisfy 0 < p < 1")), kBadInput);
  EXPECT_EQ(exit_code_of(std::invalid_argument("duplicate claim id lemma8.sqrt_bound")),
            kInternalError);
  EXPECT_EQ(exit_code_of(std::logic_error("checker decided nothing")), kInternalError);
  EXPECT_EQ(exit_code_of(std::runtime_error("quadrature did not converge")), kInternalError);
  EXPECT_EQ(exit_code_of(std::domain_error("outside the domain")), kInternalError);
}

TEST(ExitStatus, PrintableEscapesWhatCouldControlTheTerminal) {
  // ESC, BEL and the other C0 controls but the newline, DEL, the C1 controls (U+009B is CSI on a
  // UTF-8 terminal), the bidirectional overrides and bytes that are not UTF-8.
  EXPECT_EQ(printable("a\x1b[31mb\x07"
                      "c"),
            "a\\e[31mb\\ac");
  EXPECT_EQ(printable("t\tr\rn\nz"), "t\\tr\\rn\nz");
  EXPECT_EQ(printable(std::string("nul\0one\x01\x7f", 9)), "nul\\x00one\\x01\\x7f");
  EXPECT_EQ(printable("csi\xc2\x9b"
                      "2J"),
            "csi\\u009b2J");
  EXPECT_EQ(printable("rlo\xe2\x80\xaetxt"), "rlo\\u202etxt");
  EXPECT_EQ(printable("bad\xff\xfe"), "bad\\xff\\xfe");
  EXPECT_EQ(printable("overlong\xc0\xaf"), "overlong\\xc0\\xaf");
  EXPECT_EQ(printable("cut\xe2\x82"), "cut\\xe2\\x82");
  EXPECT_EQ(printable("surrogate\xed\xa0\x80"), "surrogate\\xed\\xa0\\x80");
  // Printable text, UTF-8 included, passes as it is.
  EXPECT_EQ(printable("bad.toml:3: law.c1: = 1e+300 \xce\xb7\xe2\x82\x81 \xf0\x9f\x98\x80 \\"),
            "bad.toml:3: law.c1: = 1e+300 \xce\xb7\xe2\x82\x81 \xf0\x9f\x98\x80 \\");
}

}  // namespace
}  // namespace ppfxt::app
