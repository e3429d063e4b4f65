// Exit codes: one stable number per class of failure (core/error.h), the same in `vst --help`.
#include "core/error.h"

#include <gtest/gtest.h>

#include <string>

using namespace vst;

TEST(ExitCodes, OneNumberPerClassOfFailure) {
  for (ErrorCategory c : {ErrorCategory::CaseFile, ErrorCategory::InputFile, ErrorCategory::Geometry, ErrorCategory::Usage})
    EXPECT_EQ(exit_code(c), 1) << to_string(c);
  EXPECT_EQ(exit_code(ErrorCategory::Internal), 2);
  EXPECT_EQ(exit_code(ErrorCategory::Numerical), 3);
  EXPECT_EQ(exit_code(ErrorCategory::Unconverged), 4);
  EXPECT_EQ(exit_code(ErrorCategory::Io), 5);
  EXPECT_EQ(exit_code(ErrorCategory::NotImplemented), 6);
  EXPECT_EQ(int(kExitOk), 0);
}

TEST(ExitCodes, HelpTextListsEveryCode) {
  const std::string help = exit_codes_help();
  for (int code : {kExitOk, kExitInput, kExitInternal, kExitNumerical, kExitUnconverged, kExitIo, kExitNotImplemented})
    EXPECT_NE(help.find("  " + std::to_string(code) + "  "), std::string::npos) << code;
  EXPECT_NE(help.find("--allow-unconverged"), std::string::npos);
}

TEST(ExitCodes, UnconvergedIsItsOwnCategory) {
  const Error e(ErrorCategory::Unconverged, "band R: residual 1e-2", {"out/solution.h5"});
  EXPECT_EQ(std::string(e.what()), "out/solution.h5: not converged error: band R: residual 1e-2");
}
