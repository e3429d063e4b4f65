// libFuzzer target: the IES LM-63 photometric reader.
#include "solver/lights/ies_reader.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return vst::fuzz::expect_vst_errors_only([&] { vst::lights::parse_ies(vst::fuzz::as_text(data, size), "fuzz.ies"); });
}
