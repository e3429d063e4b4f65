// libFuzzer target: the HDF5 stage-file readers — mesh.h5, solution.h5 and the regular-grid
// medium file — on the same bytes (the first byte picks the reader).
#include "mesh/io/grid_file.h"
#include "mesh/io/mesh_file.h"
#include "solver/stage/solution_file.h"
#include "tests/fuzz/fuzz_input.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < 1) return 0;
  const auto path = vst::fuzz::as_file(data + 1, size - 1, ".h5");
  return vst::fuzz::expect_vst_errors_only([&] {
    switch (data[0] % 3) {
      case 0: vst::mesh::read_mesh_file(path); break;
      case 1: vst::solver::read_solution_file(path); break;
      default: vst::mesh::read_grid_file(path); break;
    }
  });
}
