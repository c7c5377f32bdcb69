// glTF / GLB models (render::load_gltf_from_memory; .glb when the input starts with
// "glTF"): a model whose indices are in range, or RenderError.
#include <cstdint>
#include <cstdlib>
#include <string>

#include "activemap/render/gltf_model.hpp"
#include "activemap/render/render_error.hpp"
#include "fuzz_temp_path.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  const bool binary = bytes.rfind("glTF", 0) == 0;
  try {
    // External buffers resolve in an empty private folder.
    const auto model =
        activemap::render::load_gltf_from_memory(bytes, "fuzz.glb", binary, activemap::fuzz::temp_folder());
    for (const auto& p : model.primitives)
      for (uint32_t i : p.mesh.indices)
        if (i >= p.mesh.positions.size()) std::abort();
  } catch (const activemap::render::RenderError&) {
  }
  return 0;
}
