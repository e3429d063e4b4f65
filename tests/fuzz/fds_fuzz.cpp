// libFuzzer target: every FDS reader (mesh/fds): .smv, slice .sf, 3D smoke .s3d, soot density
// size index .sz, PLOT3D .q and .xyz, boundary .bf. The first byte picks the reader.
#include "mesh/fds/boundary_file.h"
#include "mesh/fds/plot3d_file.h"
#include "mesh/fds/slice_file.h"
#include "mesh/fds/smoke3d_file.h"
#include "mesh/fds/smv.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  namespace fds = vst::mesh::fds;
  const int reader = data[0] % 7;
  static const char* const kExtensions[] = {".smv", ".sf", ".s3d", ".sz", ".q", ".xyz", ".bf"};
  const std::string path = vst::fuzz::as_file(data + 1, size - 1, kExtensions[reader]).string();
  return vst::fuzz::expect_vst_errors_only([&] {
    switch (reader) {
      case 0: fds::read_smv(path); break;
      case 1: fds::read_slice_file(path); break;
      case 2: fds::read_smoke3d_file(path); break;
      case 3: fds::read_smoke3d_sizes(path); break;
      case 4: fds::read_plot3d_solution(path); break;
      case 5: fds::read_plot3d_grid(path); break;
      default: fds::read_boundary_file(path); break;
    }
  });
}
