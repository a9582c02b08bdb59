#include "membrane_check.hpp"

#include <string>

#include <fmt/format.h>

#include "erythro/core/error.hpp"

namespace erythro::analysis_detail {

void check_membrane(const Membrane& m, std::string_view who) {
  if (m.dim != 2 && m.dim != 3) throw InputError("dim", std::to_string(m.dim), "2 or 3");
  if (m.positions.size() % m.dim != 0)
    throw InputError("positions", fmt::format("{} values", m.positions.size()), "a multiple of dim");
  if (m.num_particles() < 3)
    throw InputError("positions", fmt::format("{} particles", m.num_particles()), "at least 3 particles");
  if (!m.positions.allFinite()) throw InputError("positions", "non-finite", "finite coordinates (um)");
  if (m.dim == 3) {
    if (!m.surface) throw MeshError(fmt::format("{}: a 3D membrane needs its surface topology", who));
    if (m.surface->num_vertices() != m.num_particles())
      throw MeshError(fmt::format("{}: surface has {} vertices but the membrane {} particles", who,
                                  m.surface->num_vertices(), m.num_particles()));
  }
}

}  // namespace erythro::analysis_detail
