#include "erythro/analysis/shape_metrics_json.hpp"

namespace erythro {

void add_shape_metrics_json(nlohmann::ordered_json& j, const ShapeMetrics& mt, const ProfileDeviation& evans_fung,
                            const ProfileDeviation& ponder) {
  j["diameter_um"] = mt.diameter_um;
  if (mt.dim == 3) j["diameter_minor_um"] = mt.diameter_minor_um;
  j["thickness_max_um"] = mt.thickness_max_um;
  j["thickness_min_um"] = mt.thickness_min_um;
  if (mt.dim == 3) {
    j["area_um2"] = mt.area_um2;
    j["volume_um3"] = mt.volume_um3;
  } else {
    j["perimeter_um"] = mt.perimeter_um;
    j["section_area_um2"] = mt.section_area_um2;
  }
  j["reduced_volume"] = mt.reduced_volume;
  j["branch"] = mt.branch;
  j["concavity"] = mt.concavity;
  if (!mt.section_failure.empty()) j["section_failure"] = mt.section_failure;
  j["gyration_eigenvalues_um2"] = {mt.gyration_eigenvalues[0], mt.gyration_eigenvalues[1], mt.gyration_eigenvalues[2]};
  j["evans_fung"] = {{"rms_um", evans_fung.rms_um}, {"max_um", evans_fung.max_um}};
  j["ponder"] = {{"rms_um", ponder.rms_um}, {"max_um", ponder.max_um}};
  j["profile_alignment"] =
      "centroid at the origin, axis of least gyration vertical, no scaling; rms over closest-point "
      "distances both ways, max = Hausdorff distance";
}

}  // namespace erythro
