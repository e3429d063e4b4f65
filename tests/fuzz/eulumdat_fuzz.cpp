// libFuzzer target: the EULUMDAT (.ldt) photometric reader.
#include "solver/lights/eulumdat_reader.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return vst::fuzz::expect_vst_errors_only([&] { vst::lights::parse_eulumdat(vst::fuzz::as_text(data, size), "fuzz.ldt"); });
}
