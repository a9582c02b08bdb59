#pragma once
// Bilayer-couple energy terms: the two leaflets of the membrane differ in length (2D) or area
// (3D) where the membrane bends, and a penalty on that difference makes the relaxed shape depend
// on how many lipids each leaflet holds. 2D: the thesis's "relaxed perimeter difference"
// (App. C). 3D: area-difference elasticity (ADE; Bozic, Svetina & Zeks; Lim, Wortis &
// Mukhopadhyay 2002). Positions flat in um, as in ring_terms.hpp / surface_terms.hpp.
#include <memory>
#include <span>
#include <vector>

#include "erythro/energy/element_schedule.hpp"
#include "erythro/energy/energy_term.hpp"
#include "erythro/mesh/surface_topology.hpp"

namespace erythro {

// E_d = sum_s k_d/2 ((dP_s - dP_ref_s)/dP_ref_s)^2 over sections s of the ring (thesis Eqs.
// C.1, C.2, C.10-C.13). The two leaflets are the ring offset inward and outward by d0 (a miter
// offset: the lines parallel to each link at distance d0, consecutive ones intersected). Link j
// (particle j -> j+1, length l_j) has outer offset segment l_j + d0 (t_j + t_{j+1}) and inner
// l_j - d0 (t_j + t_{j+1}), t_i = tan(phi_i/2), phi_i the signed turning angle at particle i
// (pi - internal angle, positive for a left/convex turn; see RingBending). A section is a run of
// consecutive links, and its perimeter difference is dP_s = sum_{j in s} 2 d0 (t_j + t_{j+1})
// (um). Particles counter-clockwise, N >= 3.
class RingLeafletDifference final : public EnergyTerm {
 public:
  // Links first_link, first_link + 1, ..., first_link + links - 1 (indices mod N; link j joins
  // particle j to j + 1). 1 <= links <= N; links == N is the whole ring.
  struct Section {
    int first_link;
    int links;
  };

  // num_particles: N >= 3. sections: at least one; they may overlap (their energies add).
  // d0_um: leaflet offset d0 > 0, um (distance of each leaflet from the ring line).
  // k_d_pNum: k_d >= 0, pN*um. dp_ref_um: size sections.size(), the relaxed dP_ref_s > 0, um.
  // l0_mean_um: mean link length, um (kept for parity with the other terms; unused, since
  // characteristic_force() is 0). Throws InputError naming the field on a bad value.
  RingLeafletDifference(int num_particles, std::vector<Section> sections, double d0_um, double k_d_pNum,
                        std::vector<double> dp_ref_um, double l0_mean_um);
  std::string_view name() const override { return "leaflet_difference"; }
  std::string_view symbol() const override { return "E_d"; }
  double evaluate(std::span<const double> x, std::span<double> grad) const override;
  // 0: a stiff penalty, like the global ones, that must not set the convergence force scale.
  double characteristic_force() const override { return 0.0; }
  // A section couples all of its particles (each dP_s is a sum over the whole run), beyond the
  // model's interaction graph, so Newton's preconditioner must not differentiate it as a local
  // term; Hessian-vector products (differences of the full gradient) still take it exactly.
  // It has no single rank-one part (one per section), so rank_one_hessian stays the default 0.
  bool is_global() const override { return true; }

  // dP_s (um) of section s at positions x (size 2 * num_particles, um), for reports.
  static double section_difference(std::span<const double> x, int num_particles, const Section& s, double d0_um);

  const std::vector<Section>& sections() const { return sections_; }

 private:
  int n_;
  std::vector<Section> sections_;  // first_link normalised to [0, N)
  double d0_, k_;
  std::vector<double> dp_ref_;
};

// `count` sections of `links_per_section` links each on a ring of num_particles = N particles,
// section k starting at link round(k N / count), k = 0..count-1. Throws InputError for N < 3,
// count < 1, links_per_section < 1, or count * links_per_section > N (sections would overlap).
std::vector<RingLeafletDifference::Section> evenly_spaced_sections(int num_particles, int count, int links_per_section);

// E_ADE = (k_r pi / (2 A0 D^2)) (Delta A - Delta A0)^2 = (2 pi k_r / A0) (M - M0)^2, the
// area-difference elasticity of a bilayer of leaflet separation D, with Delta A = 2 D M and
// M = (1/2) sum_edges l_e beta_e the integrated mean curvature (um): l_e the edge length, beta_e
// the signed exterior dihedral angle across the edge (pi - internal angle; positive where convex).
// A0 is a constant, the reference surface area: the term is written at fixed area, which the
// local area term (SurfaceLocalArea) enforces; D cancels. The target is given reduced,
// Delta a0 = Delta A0 / (8 pi D R_A) with R_A = sqrt(A0 / (4 pi)), so M0 = 4 pi R_A Delta a0 (a
// sphere has Delta a = 1). Triangles outward-oriented, as SurfaceTopology guarantees.
class SurfaceAreaDifference final : public EnergyTerm {
 public:
  // k_r_pNum: non-local bending modulus k_r >= 0, pN*um. reduced_target: Delta a0, dimensionless,
  // finite. reference_area_um2: A0 > 0, um^2. l0_mean_um: mean edge length, um (kept for parity;
  // unused, since characteristic_force() is 0). Throws InputError naming the field on a bad value.
  SurfaceAreaDifference(std::shared_ptr<const SurfaceTopology> topo, double k_r_pNum, double reduced_target,
                        double reference_area_um2, double l0_mean_um);
  std::string_view name() const override { return "area_difference"; }
  std::string_view symbol() const override { return "E_ADE"; }
  double evaluate(std::span<const double> x, std::span<double> grad) const override;
  bool add_hessian(std::span<const double> x, BlockHessian& h) const override;
  double characteristic_force() const override { return 0.0; }
  // M couples every particle: the Hessian is c dM dM^T + c (M - M0) d2M, dense rank one near M0.
  bool is_global() const override { return true; }
  // v = dM/dx (size 3N, um/um), returns c = 4 pi k_r / A0 (pN/um), E = c/2 (M - M0)^2.
  double rank_one_hessian(std::span<const double> x, std::span<double> v) const override;

  // M = (1/2) sum_edges l_e beta_e, um, at positions x (size 3 * num_vertices, um).
  static double integrated_mean_curvature(std::span<const double> x, const SurfaceTopology& topo);
  // Delta a = M / (4 pi R_A), R_A = sqrt(A0 / (4 pi)); dimensionless (1 for a sphere of area A0).
  static double reduced_area_difference(std::span<const double> x, const SurfaceTopology& topo,
                                        double reference_area_um2);

  double target_mean_curvature() const { return m0_; }  // M0, um

 private:
  std::shared_ptr<const SurfaceTopology> topo_;
  double k_, a0_, m0_;
  detail::ElementSchedule schedule_;  // the hinges' (evaluate)
};

}  // namespace erythro
