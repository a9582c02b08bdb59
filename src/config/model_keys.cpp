#include "model_keys.hpp"

#include <limits>

#include "erythro/config/quantity.hpp"
#include "erythro/core/error.hpp"

namespace erythro::config_detail {
namespace {

enum class Slot { N, Radius, Alpha0, Scaling, Reduction, Stretch, Bend, Area, Volume };

struct ModelKey {
  std::string_view name;
  int dim;  // 0: both dimensions
  Slot slot;
  QuantityKind kind;  // for dimensional values
};

// k_a (2D) is a global area penalty, an energy; k_A (3D) is a local area stiffness, J/m^4.
constexpr ModelKey kModelKeys[] = {
    {"n", 0, Slot::N, QuantityKind::Dimensionless},
    {"radius", 0, Slot::Radius, QuantityKind::Length},
    {"R_A", 2, Slot::Reduction, QuantityKind::Dimensionless},
    {"R_V", 3, Slot::Reduction, QuantityKind::Dimensionless},
    {"k_l", 2, Slot::Stretch, QuantityKind::StretchStiffness},
    {"k_L", 3, Slot::Stretch, QuantityKind::StretchStiffness},
    {"k_b", 2, Slot::Bend, QuantityKind::BendingStiffness},
    {"k_B", 3, Slot::Bend, QuantityKind::BendingStiffness},
    {"k_a", 2, Slot::Area, QuantityKind::Energy},
    {"k_A", 3, Slot::Area, QuantityKind::AreaStiffness},
    {"k_V", 3, Slot::Volume, QuantityKind::Energy},
    {"alpha0", 0, Slot::Alpha0, QuantityKind::Angle},
    {"scaling", 0, Slot::Scaling, QuantityKind::Dimensionless},
};

}  // namespace

std::vector<std::string_view> model_keys(int dim) {
  std::vector<std::string_view> out;
  for (const ModelKey& k : kModelKeys)
    if (k.dim == 0 || k.dim == dim) out.push_back(k.name);
  return out;
}

std::string join(const std::vector<std::string_view>& names) {
  std::string out;
  for (std::string_view n : names) {
    if (!out.empty()) out += ", ";
    out += n;
  }
  return out;
}

ModelKeyStatus read_model_key(const TomlNode& node, int dim, const std::string& field, ModelOverrides& out) {
  const ModelKey* key = nullptr;
  for (const ModelKey& k : kModelKeys)
    if (k.name == node.key) key = &k;
  if (key == nullptr) return ModelKeyStatus::Unknown;
  if (key->dim != 0 && key->dim != dim) return ModelKeyStatus::OtherDimension;

  switch (key->slot) {
    case Slot::N: {
      const std::int64_t n = read_integer(node, field);
      if (n < std::numeric_limits<int>::min() || n > std::numeric_limits<int>::max())
        throw InputError(field, node.text, "a particle count that fits an int");
      out.n = static_cast<int>(n);
      break;
    }
    case Slot::Radius: out.radius_um = read_quantity(node, key->kind, field); break;
    case Slot::Alpha0: out.alpha0_deg = read_quantity(node, key->kind, field); break;
    case Slot::Scaling: out.scaling = parse_coefficient_scaling(read_string(node, field), field); break;
    case Slot::Reduction: out.reduction = read_number(node, field); break;
    case Slot::Stretch: out.k_stretch = read_quantity(node, key->kind, field); break;
    case Slot::Bend: out.k_bend = read_quantity(node, key->kind, field); break;
    case Slot::Area: out.k_area = read_quantity(node, key->kind, field); break;
    case Slot::Volume: out.k_volume = read_quantity(node, key->kind, field); break;
  }
  return ModelKeyStatus::Stored;
}

}  // namespace erythro::config_detail
