// read_mesh: dispatch on the file extension.
#include "erythro/io/mesh_io.hpp"

#include <algorithm>
#include <cctype>
#include <string>

#include "erythro/core/error.hpp"

namespace erythro {

MeshData read_mesh(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".off") return read_off(path);
  if (ext == ".vtp") return read_vtp(path);
  throw InputError("mesh file", path.string(), "a .off or .vtp file");
}

}  // namespace erythro
