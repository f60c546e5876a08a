#include "models/porous/PorousMedium.hpp"
#include "models/porous/ResistanceLaw.hpp"
#include <algorithm>
#include <cstdio>
#include <string>

namespace holdfast {

namespace {

// One zone's options, -porous_zone<k>_*; false in *found when it names no shape.
PetscErrorCode ReadZone(MPI_Comm comm, int k, int dim, double nu, double g,
                        const std::vector<std::string> &regions, PorousZone *zone, bool *found) {
  const std::string p = "-porous_zone" + std::to_string(k) + "_";
  auto name = [&](const char *s) { return p + s; };
  ResistanceParameters r;
  PetscInt law = (PetscInt)r.law, nbox = 2 * dim, nvert = 64;
  PetscBool hasBox = PETSC_FALSE, hasPolygon = PETSC_FALSE, hasRegion = PETSC_FALSE;
  double vertices[64] = {0};
  char region[256] = "";
  const std::string title = "Porous zone " + std::to_string(k) + " (-help shows zone 0; zones 0-" +
                            std::to_string(PorousMedium::kMaxZones - 1) + " take the same options)";
  PetscOptionsBegin(comm, NULL, title.c_str(), "holdfast");
  PetscCall(PetscOptionsRealArray(name("box").c_str(), "Box xmin,xmax,ymin,ymax[,zmin,zmax] [m]", NULL,
                                  zone->box, &nbox, &hasBox));
  PetscCall(PetscOptionsRealArray(
      name("polygon").c_str(),
      "Convex polygon x0,v0,x1,v1,... in the (x, vertical) plane, extruded along y in 3D [m]", NULL, vertices,
      &nvert, &hasPolygon));
  PetscCall(PetscOptionsString(name("region").c_str(), "Gmsh volume region (physical name) of the zone", NULL,
                               region, region, sizeof region, &hasRegion));
  PetscCall(PetscOptionsReal(name("porosity").c_str(), "Porosity n [-]", NULL, zone->porosity,
                             &zone->porosity, NULL));
  PetscCall(PetscOptionsEList(name("law").c_str(), "Resistance law", NULL, kResistanceLawNames,
                              kNumResistanceLaws, kResistanceLawNames[law], &law, NULL));
  PetscCall(PetscOptionsReal(name("linear").c_str(), "Linear resistance A~ (law coefficients) [1/s]", NULL,
                             r.linear, &r.linear, NULL));
  PetscCall(PetscOptionsReal(name("quadratic").c_str(), "Quadratic resistance B~ (law coefficients) [1/m]",
                             NULL, r.quadratic, &r.quadratic, NULL));
  PetscCall(PetscOptionsReal(name("hydraulic_a").c_str(),
                             "A* of i = A* v + B* v^2 (law hydraulic-gradient) [s/m]", NULL, r.hydraulicA,
                             &r.hydraulicA, NULL));
  PetscCall(PetscOptionsReal(name("hydraulic_b").c_str(),
                             "B* of i = A* v + B* v^2 (law hydraulic-gradient) [s^2/m^2]", NULL, r.hydraulicB,
                             &r.hydraulicB, NULL));
  PetscCall(PetscOptionsReal(name("d50").c_str(), "Mean grain diameter D50 [m]", NULL, r.d50, &r.d50, NULL));
  PetscCall(PetscOptionsReal(name("alpha").c_str(), "Linear constant alpha of Ergun/Engelund/van Gent [-]",
                             NULL, r.alpha, &r.alpha, NULL));
  PetscCall(PetscOptionsReal(name("beta").c_str(), "Quadratic constant beta of Ergun/Engelund/van Gent [-]",
                             NULL, r.beta, &r.beta, NULL));
  PetscCall(PetscOptionsReal(name("kc").c_str(), "Keulegan-Carpenter number of van Gent, 0: steady flow [-]",
                             NULL, r.keuleganCarpenter, &r.keuleganCarpenter, NULL));
  PetscCall(PetscOptionsReal(name("permeability").c_str(),
                             "Intrinsic permeability k (Darcy, Forchheimer) [m^2]", NULL, r.permeability,
                             &r.permeability, NULL));
  PetscCall(PetscOptionsReal(name("form_drag").c_str(), "Form-drag constant c_F (Forchheimer) [-]", NULL,
                             r.formDrag, &r.formDrag, NULL));
  PetscCall(PetscOptionsReal(name("added_mass").c_str(), "Added-mass coefficient C~ of (2.17) [-]", NULL,
                             zone->addedMass, &zone->addedMass, NULL));
  PetscOptionsEnd();
  *found = hasBox || hasPolygon || hasRegion;
  if (!*found) return 0;
  PetscCheck(hasBox + hasPolygon + hasRegion == 1, comm, PETSC_ERR_ARG_INCOMP,
             "%sbox, %spolygon and %sregion exclude each other", p.c_str(), p.c_str(), p.c_str());
  if (hasRegion) {
    const auto it = std::find(regions.begin(), regions.end(), std::string(region));
    std::string known;
    for (const std::string &r : regions) known += " " + r;
    PetscCheck(it != regions.end(), comm, PETSC_ERR_ARG_WRONG,
               "%sregion %s: the mesh has no region of that name (its regions:%s)", p.c_str(), region,
               known.c_str());
    zone->shape = PorousZone::Region;
    zone->region = (int)(it - regions.begin());
  } else if (hasBox) {
    PetscCheck(nbox == 2 * dim, comm, PETSC_ERR_ARG_SIZ,
               "%sbox needs %d numbers (min,max per direction), got %d", p.c_str(), 2 * dim, (int)nbox);
    for (int d = 0; d < dim; ++d)
      PetscCheck(zone->box[2 * d] < zone->box[2 * d + 1], comm, PETSC_ERR_ARG_OUTOFRANGE,
                 "%sbox: min must be below max in direction %d", p.c_str(), d);
    zone->shape = PorousZone::Box;
  } else {
    PetscCheck(nvert >= 6 && nvert % 2 == 0, comm, PETSC_ERR_ARG_SIZ,
               "%spolygon needs x,y pairs of at least 3 vertices, got %d numbers", p.c_str(), (int)nvert);
    zone->shape = PorousZone::Polygon;
    zone->vertices.assign(vertices, vertices + nvert);
  }
  PetscCheck(zone->porosity > 0 && zone->porosity <= 1, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "%sporosity must lie in (0, 1], got %g", p.c_str(), zone->porosity);
  PetscCheck(zone->addedMass >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "%sadded_mass must be >= 0, got %g",
             p.c_str(), zone->addedMass);
  r.law = (ResistanceLaw)law;
  const std::string problem = CheckResistance(r);
  PetscCheck(problem.empty(), comm, PETSC_ERR_ARG_OUTOFRANGE, "%slaw %s: %s", p.c_str(),
             kResistanceLawNames[law], problem.c_str());
  const ResistanceCoefficients c = Resistance(r, zone->porosity, nu, g);
  zone->linear = c.linear;
  zone->quadratic = c.quadratic;
  return 0;
}

} // namespace

PetscErrorCode PorousMedium::create(MPI_Comm comm, int dim, double nu, double g,
                                    const std::vector<std::string> &regions) {
  dim_ = dim;
  PetscInt form = (PetscInt)formulation_, fraction = (PetscInt)fractionForm_;
  PetscOptionsBegin(comm, NULL, "Rigid porous media (thesis ch. 2)", "holdfast");
  PetscCall(PetscOptionsEList("-porous_formulation",
                              "none; f1: Darcy velocity (v^, p); f2: fluid velocity (v^F, p); f3: simplified "
                              "(v^, p) without 1/n on the fluid terms",
                              NULL, kPorousFormulationNames, 4, kPorousFormulationNames[form], &form, NULL));
  PetscCall(PetscOptionsEList("-porous_fraction_form",
                              "Water-fraction transport: conservative d(nc)/dt + div(c v^) or thesis (2.46) "
                              "dc/dt + div(c v^/n_f)",
                              NULL, kPorousFractionFormNames, 2, kPorousFractionFormNames[fraction],
                              &fraction, NULL));
  PetscCall(PetscOptionsReal("-porous_smoothing",
                             "Width of the linear porosity ramp across zone boundaries [m]", NULL, smoothing_,
                             &smoothing_, NULL));
  PetscOptionsEnd();
  PetscCheck(smoothing_ >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-porous_smoothing must be >= 0 [m]");
  formulation_ = (PorousFormulation)form;
  fractionForm_ = (PorousFractionForm)fraction;
  // Zone 0 is always read (so that -help lists its options); the others when an option names them.
  char *all;
  PetscCall(PetscOptionsGetAll(NULL, &all));
  const std::string given(all);
  PetscCall(PetscFree(all));
  zones_.clear();
  for (int k = 0; k < kMaxZones; ++k) {
    const std::string prefix = "-porous_zone" + std::to_string(k) + "_";
    const bool named = given.find(prefix) != std::string::npos;
    if (k > 0 && !named) continue;
    PorousZone z;
    bool found;
    PetscCall(ReadZone(comm, k, dim, nu, g, regions, &z, &found));
    PetscCheck(found || !named, comm, PETSC_ERR_ARG_WRONG,
               "Porous zone %d has options but no %sbox, %spolygon or %sregion", k, prefix.c_str(),
               prefix.c_str(), prefix.c_str());
    if (found) zones_.push_back(z);
  }
  PetscCheck(zones_.empty() || active(), comm, PETSC_ERR_ARG_INCOMP,
             "Porous zones are given but -porous_formulation is none; choose f1, f2 or f3");
  return 0;
}

PetscErrorCode PorousMedium::checkRegions(MPI_Comm comm, const std::vector<CellGeom> &cells,
                                          const std::vector<std::string> &regions) const {
  for (size_t k = 0; k < zones_.size(); ++k) {
    if (zones_[k].shape != PorousZone::Region) continue;
    long local = 0, total;
    for (const CellGeom &c : cells) local += c.region == zones_[k].region;
    PetscCallMPI(MPI_Allreduce(&local, &total, 1, MPI_LONG, MPI_SUM, comm));
    PetscCheck(
        total > 0, comm, PETSC_ERR_ARG_WRONG,
        "Porous zone %d: region %s holds no cells (a boundary region, or a mesh without volume regions)",
        (int)k, regions[zones_[k].region].c_str());
  }
  return 0;
}

PorousMaterial PorousMedium::at(const CellGeom &cell) const {
  PorousMaterial m;
  for (const PorousZone &z : zones_) {
    double s;
    if (z.shape == PorousZone::Region)
      s = cell.region == z.region ? 1.0 : 0.0;
    else {
      const double d = z.signedDistance(cell.x, dim_);
      s = smoothing_ > 0 ? std::clamp(0.5 + d / smoothing_, 0.0, 1.0) : (d >= 0 ? 1.0 : 0.0);
    }
    if (s == 0) continue;
    m.porosity += s * (z.porosity - m.porosity);
    m.linear += s * (z.linear - m.linear);
    m.quadratic += s * (z.quadratic - m.quadratic);
    m.addedMass += s * (z.addedMass - m.addedMass);
  }
  return m;
}

} // namespace holdfast
