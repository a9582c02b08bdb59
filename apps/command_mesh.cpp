// erythro mesh: write the initial circle/sphere.
#include <cstdio>

#include "commands.hpp"
#include "erythro/core/error.hpp"
#include "erythro/config/quantity.hpp"
#include "erythro/io/mesh_io.hpp"
#include "erythro/mesh/generators.hpp"
#include "erythro/io/output_path.hpp"

namespace erythro::cli {

Runner add_mesh_command(CLI::App& app) {
  struct Args {
    int n = 482, dim = 3;
    std::string radius = "3.3um", out = "sphere.off";
  };
  auto a = std::make_shared<Args>();
  CLI::App* sub = app.add_subcommand("mesh", "Write the initial mesh (3D geodesic sphere as .off/.vtp, 2D ring as .vtp)");
  sub->add_option("--n", a->n, "particles (3D: 10k^2+2 or 30k^2+2)")->capture_default_str();
  sub->add_option("--radius", a->radius, "radius with unit, e.g. 3.3um")->capture_default_str();
  sub->add_option("--dim", a->dim, "2 or 3")->capture_default_str();
  sub->add_option("--out", a->out, "output file (.off or .vtp)")->capture_default_str();
  return [a] {
    check_output_file(a->out, "--out");
    const double r = parse_quantity(a->radius, QuantityKind::Length, "--radius");
    if (a->dim != 2 && a->dim != 3) throw InputError("--dim", std::to_string(a->dim), "2 or 3");
    const Membrane m = a->dim == 2 ? make_ring(a->n, r) : make_sphere_with_count(a->n, r);
    const std::filesystem::path out(a->out);
    if (out.extension() == ".off") {
      if (a->dim != 3) throw InputError("--out", a->out, "a .vtp file for a 2D ring (OFF holds surfaces)");
      write_off(out, *m.surface, m.positions);
    } else if (out.extension() == ".vtp") {
      write_vtp(out, m.dim, m.surface.get(), m.positions);
    } else {
      throw InputError("--out", a->out, "a file ending in .off or .vtp");
    }
    std::printf("wrote %s: %s, %d particles, radius %g um\n", a->out.c_str(),
                a->dim == 2 ? "ring" : describe_sphere_count(a->n).c_str(), m.num_particles(), r);
    return kExitOk;
  };
}

}  // namespace erythro::cli
