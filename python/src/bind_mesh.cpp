// Meshes: the initial sphere or circle, mesh files, refinement; positions and triangles as numpy.
#include <pybind11/stl.h>

#include "bindings.hpp"
#include "erythro/config/quantity.hpp"
#include "erythro/core/error.hpp"
#include "erythro/io/mesh_io.hpp"
#include "erythro/mesh/generators.hpp"

namespace erythro::python {

double length_um(const py::handle& value, const std::string& field) {
  if (py::isinstance<py::str>(value)) return parse_quantity(value.cast<std::string>(), QuantityKind::Length, field);
  if (py::isinstance<py::bool_>(value) || !(py::isinstance<py::float_>(value) || py::isinstance<py::int_>(value)))
    throw InputError(field, py::str(py::repr(value)).cast<std::string>(), "a length: a number in um or a string with its unit, e.g. \"3.3um\"");
  return value.cast<double>();
}

namespace {

using MeshPtr = std::shared_ptr<Membrane>;

py::object triangles(const Membrane& m) {
  if (!m.surface) return py::none();
  const auto& t = m.surface->triangles();
  py::array_t<int> out({static_cast<py::ssize_t>(t.size()), py::ssize_t{3}});
  int* p = out.mutable_data();
  for (const auto& tri : t)
    for (int v : tri) *p++ = v;
  return out;
}

}  // namespace

void bind_mesh(py::module_& m) {
  py::class_<Membrane, MeshPtr>(m, "Mesh",
                                "A membrane mesh: particle positions (um) and, in 3D, the triangulated surface, with the "
                                "stress-free reference (the initial sphere or circle) its energy is measured from.")
      .def_property_readonly("dim", [](const Membrane& a) { return a.dim; }, "2 (ring) or 3 (closed surface)")
      .def_property_readonly("n", &Membrane::num_particles, "number of particles N")
      .def_property_readonly("positions", [](const Membrane& a) { return to_array(a.positions, a.dim); },
                             "particle positions, um, float64 array (N, dim) (a copy)")
      .def_property_readonly("reference", [](const Membrane& a) { return to_array(a.reference, a.dim); },
                             "stress-free reference positions, um, (N, dim) (a copy)")
      .def_property_readonly("reference_radius_um", [](const Membrane& a) { return a.reference_radius; },
                             "radius of the reference sphere or circle, um")
      .def_property_readonly("triangles", &triangles, "3D: outward-oriented triangles, int32 array (T, 3); 2D: None")
      .def(
          "with_positions",
          [](const Membrane& a, const py::object& x) {
            auto b = std::make_shared<Membrane>(a);
            b->positions = positions_from(x, a.num_particles(), a.dim, "positions");
            return b;
          },
          py::arg("positions"), "The same mesh and reference with other positions ((N, dim), um).")
      .def(
          "write",
          [](const Membrane& a, const std::string& path) {
            const std::filesystem::path p(path);
            if (p.extension() == ".off") {
              if (!a.surface) throw InputError("path", path, "a .vtp file for a 2D ring (OFF holds 3D surfaces only)");
              write_off(p, *a.surface, a.positions);
            } else if (p.extension() == ".vtp") {
              write_vtp(p, a.dim, a.surface.get(), a.positions);
            } else {
              throw InputError("path", path, "a file name ending in .vtp (VTK PolyData, ParaView) or .off");
            }
          },
          py::arg("path"), "Writes the shape as .vtp (ParaView) or .off.")
      .def("__repr__", [](const Membrane& a) {
        return "<erythro.Mesh " + std::to_string(a.dim) + "D, N=" + std::to_string(a.num_particles()) +
               (a.surface ? ", " + std::to_string(a.surface->num_triangles()) + " triangles>" : ">");
      });

  m.def(
      "sphere",
      [](int n, const py::object& radius) { return std::make_shared<Membrane>(make_sphere_with_count(n, length_um(radius, "radius"))); },
      py::arg("n"), py::arg("radius") = 3.3,
      "The geodesic icosahedral sphere with n vertices (10k^2+2 or 30k^2+2, e.g. 482, 1922), radius in um or with a unit.");
  m.def(
      "ring",
      [](int n, const py::object& radius) {
        if (n < 3) throw InputError("n", std::to_string(n), "a ring of at least 3 particles");
        return std::make_shared<Membrane>(make_ring(n, length_um(radius, "radius")));
      },
      py::arg("n"), py::arg("radius") = 3.3, "A 2D ring of n particles on a circle (radius in um or with a unit).");
  m.def(
      "read_mesh",
      [](const std::string& path, int dim, const py::object& radius) {
        if (dim != 2 && dim != 3) throw InputError("dim", std::to_string(dim), "2 or 3");
        return std::make_shared<Membrane>(load_membrane(path, dim, length_um(radius, "reference_radius")));
      },
      py::arg("path"), py::arg("dim") = 3, py::arg("reference_radius") = 3.3,
      "A mesh file (.vtp, e.g. a run's shape.vtp, or .off) as a Mesh; its reference is the file's own (shape.vtp's "
      "displacement_um) or the mesh projected onto the sphere/circle of reference_radius.");
  m.def(
      "refine", [](const Membrane& a) { return std::make_shared<Membrane>(refine(a)); }, py::arg("mesh"),
      "Adaptive refinement (thesis Sec. 3.2.4): 3D every triangle split in four, 2D every link halved.");
}

}  // namespace erythro::python
