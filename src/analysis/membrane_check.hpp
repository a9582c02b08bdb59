#pragma once
// Private to src/analysis: the checks every measurement makes of the membrane it is given.
#include <string_view>

#include "erythro/mesh/membrane.hpp"

namespace erythro::analysis_detail {

// InputError for dim not 2/3, positions not a multiple of dim, fewer than 3 particles or
// non-finite coordinates; MeshError (naming `who`) for a 3D membrane without a matching surface.
void check_membrane(const Membrane& m, std::string_view who);

}  // namespace erythro::analysis_detail
