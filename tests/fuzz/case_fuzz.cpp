// libFuzzer target: the case-file parser (TOML syntax, keys, types, ranges, -D overrides).
#include "core/case.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return vst::fuzz::expect_vst_errors_only([&] { vst::parse_case(vst::fuzz::as_text(data, size), "fuzz.toml"); });
}
