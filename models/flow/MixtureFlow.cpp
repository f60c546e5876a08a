#include "models/flow/MixtureFlow.hpp"
#include "models/flow/ManufacturedSourceTerm.hpp"
#include "models/flow/ManufacturedStress.hpp"
#include "models/flow/MomentumTerm.hpp"
#include "models/flow/NewtonianMixtureStress.hpp"
#include "models/flow/PressureLevelTerm.hpp"
#include "models/flow/RhieChowContinuity.hpp"
#include "models/granular/DisplacementTerm.hpp"
#include "models/granular/DruckerPragerStress.hpp"
#include "models/granular/PlasticStrainTerm.hpp"
#include "models/granular/SolidVelocityTerm.hpp"
#include "models/flow/WallForce.hpp"
#include "models/frame/RollingFrame.hpp"
#include "models/porous/PorousResistanceTerm.hpp"
#include "models/vof/FractionTransport.hpp"
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <petscsys.h>

namespace holdfast {

PetscErrorCode MixtureFlow::create(MPI_Comm comm, const Mesh &mesh, Kind kind,
                                   std::unique_ptr<Physics> *physics) {
  const bool freeSurface = kind != Kind::SinglePhase;
  const int dim = mesh.dim;
  const std::vector<std::string> &regions = mesh.regions;
  auto m = std::make_unique<MixtureFlow>();
  m->dim_ = dim;
  m->layout_.dim = dim;
  m->iv_ = m->layout_.add("velocity", dim, FieldRole::Velocity);
  m->ip_ = m->layout_.add("pressure", 1, FieldRole::Pressure);
  const bool granular = kind == Kind::Granular;
  if (granular) m->phase_ = "soil";
  std::unique_ptr<FlowTerm> term;
  PetscCall(
      RhieChowContinuity::create(comm, m->layout_, granular, &m->porous_, &m->body_, &m->upwind_, &term));
  m->terms_.push_back(std::move(term));
  if (freeSurface) {
    PetscCall(FractionTransport::create(comm, m->phase_, &m->layout_, &m->mix_, &m->porous_, &term));
    m->terms_.push_back(std::move(term));
    m->ic_ = m->layout_.fields[m->layout_.find(FieldRole::Fraction)].offset;
  }
  if (granular) { // the soil's own terms: the displacement and its carrier
    PetscBool displacement = PETSC_FALSE, plastic = PETSC_FALSE;
    PetscInt carrier = 0;
    static const char *const carriers[] = {"soil", "elliptic"};
    PetscOptionsBegin(comm, NULL, "Eulerian displacement of the soil (thesis 3.1.5)", "holdfast");
    PetscCall(PetscOptionsBool(
        "-granular_displacement",
        "Transport the displacement with the soil velocity c_S v and write the Euler-Almansi "
        "strains (3.23, 3.33)",
        NULL, displacement, &displacement, NULL));
    PetscCall(
        PetscOptionsEList("-granular_displacement_velocity",
                          "Velocity carrying the displacement: soil (c_S v, 3.34) or elliptic (the solid "
                          "velocity of 5.3, its own field)",
                          NULL, carriers, 2, carriers[carrier], &carrier, NULL));
    PetscCall(PetscOptionsBool("-granular_plastic_strain",
                               "Transport the accumulated plastic strain, the integral of lambda_dot (3.19) "
                               "along the soil's motion [-], and monitor its largest value in the soil",
                               NULL, plastic, &plastic, NULL));
    PetscOptionsEnd();
    if (displacement && carrier == 1) {
      PetscCall(SolidVelocityTerm::create(comm, &m->layout_, &term));
      m->terms_.push_back(std::move(term));
    }
    if (displacement) {
      PetscCall(DisplacementTerm::create(comm, &m->layout_, &m->upwind_, &term));
      m->terms_.push_back(std::move(term));
    }
    if (plastic) {
      PetscCall(PlasticStrainTerm::create(&m->layout_, &m->upwind_, &term));
      m->terms_.push_back(std::move(term));
    }
  }
  PetscCheck(m->layout_.components <= kMaxComponents, comm, PETSC_ERR_SUP,
             "MixtureFlow holds at most %d unknowns", kMaxComponents);
  MixtureProperties &mix = m->mix_;
  mix.twoPhase = freeSurface;
  if (granular) mix.densityHeavy = 2650;
  m->body_.gravity.dim = dim;
  m->body_.gravity.g[dim - 1] = freeSurface ? -9.81 : 0.0;

  PetscInt mms = 0, ng = dim;
  PetscInt level = (PetscInt)PressureLevelKind::Pin;
  PetscBool hasBoxes = PETSC_FALSE, levelSetByUser = PETSC_FALSE, hydro = PETSC_TRUE;
  const char *mmsNames[] = {"none", "steady", "unsteady"};
  constexpr int kMaxBoxes = 8;
  double boxes[kMaxBoxes * 6] = {0};
  PetscInt nbox = kMaxBoxes * 2 * dim, nvel = dim, interpolation = (PetscInt)mix.interpolation.kind,
           faceViscosity = (PetscInt)(granular ? FaceViscosityKind::Harmonic : FaceViscosityKind::Arithmetic);
  double dxRef = 0;
  const std::string icBoxOption = "-ic_" + m->phase_ + "_box";
  PetscBool gravitySet = PETSC_FALSE, levelSet = PETSC_FALSE, heapSet = PETSC_FALSE;
  double heap[3] = {0, 0, 0};
  PetscInt nheap = 3;
  PetscOptionsBegin(comm, NULL, "Incompressible (mixture) flow", "holdfast");
  PetscCall(PetscOptionsReal("-flow_density", "Density of the single fluid [kg/m^3]", NULL, mix.density,
                             &mix.density, NULL));
  PetscCall(PetscOptionsReal("-flow_viscosity", "Dynamic viscosity of the single fluid [Pa s]", NULL,
                             mix.viscosity, &mix.viscosity, NULL));
  PetscCall(PetscOptionsRealArray("-flow_gravity", "Gravity vector, any direction [m/s^2]", NULL,
                                  m->body_.gravity.g, &ng, &gravitySet));
  PetscCall(PetscOptionsReal("-flow_upwind_smoothing",
                             "Velocity width of the smoothed upwind switch, 0 for a hard switch [m/s]", NULL,
                             m->upwind_.velocityScale, &m->upwind_.velocityScale, NULL));
  PetscCall(PetscOptionsEList(
      "-flow_face_viscosity",
      "Face viscosity: arithmetic or harmonic mean of the cells' (harmonic: default for granular), or face "
      "(the stress model at the face's pressure, fraction and strain rate)",
      NULL, kFaceViscosityNames, 3, kFaceViscosityNames[faceViscosity], &faceViscosity, NULL));
  PetscCall(
      PetscOptionsEList("-flow_pressure_level",
                        "Level of the pressure: pin (zero in one cell), mean (zero mean, by a Lagrange "
                        "multiplier, the global field pressure_level) or boundary (an outlet fixes it); "
                        "default pin when no boundary fixes the pressure, boundary otherwise",
                        NULL, kPressureLevelNames, 3, kPressureLevelNames[level], &level, &levelSetByUser));
  PetscCall(PetscOptionsEList("-mms", "Manufactured solution (verification)", NULL, mmsNames, 3, mmsNames[0],
                              &mms, NULL));
  PetscCall(PetscOptionsReal("-mms_viscosity", "Base viscosity mu0 of the manufactured solution [Pa s]", NULL,
                             m->mms_.viscosity, &m->mms_.viscosity, NULL));
  PetscCall(PetscOptionsRealArray("-ic_velocity", "Initial (superficial) velocity [m/s]", NULL,
                                  m->icVelocity_, &nvel, NULL));
  PetscCall(PetscOptionsBool("-ic_hydrostatic", "Start from the hydrostatic pressure of the initial fluid",
                             NULL, hydro, &hydro, NULL));
  if (freeSurface) { // the phase fraction's options, listed by -help only where there is one
    PetscCall(PetscOptionsReal("-vof_density_water", "Density of water [kg/m^3]", NULL, mix.densityHeavy,
                               &mix.densityHeavy, NULL));
    PetscCall(PetscOptionsReal("-vof_density_air", "Density of air [kg/m^3]", NULL, mix.densityLight,
                               &mix.densityLight, NULL));
    PetscCall(PetscOptionsReal("-vof_viscosity_water", "Viscosity of water [Pa s]", NULL, mix.viscosityHeavy,
                               &mix.viscosityHeavy, NULL));
    PetscCall(PetscOptionsReal("-vof_viscosity_air", "Viscosity of air [Pa s]", NULL, mix.viscosityLight,
                               &mix.viscosityLight, NULL));
    PetscCall(
        PetscOptionsRealArray(icBoxOption.c_str(),
                              ("Initial " + m->phase_ +
                               ": boxes xmin,xmax,ymin,ymax[,zmin,zmax], one after the other (up to 8) [m]")
                                  .c_str(),
                              NULL, boxes, &nbox, &hasBoxes));
    PetscCall(PetscOptionsReal(("-ic_" + m->phase_ + "_level").c_str(),
                               ("Initial " + m->phase_ +
                                " below this height, measured against gravity from the origin (-g.x/|g|) [m]")
                                   .c_str(),
                               NULL, m->icLevel_, &m->icLevel_, &levelSet));
    PetscCall(
        PetscOptionsRealArray(("-ic_" + m->phase_ + "_heap").c_str(),
                              ("Initial " + m->phase_ +
                               " below the heap h_max - s (x1 - x_c)^2 (thesis 6.12): h_max [m], s [1/m], "
                               "x_c [m]")
                                  .c_str(),
                              NULL, heap, &nheap, &heapSet));
    PetscCall(PetscOptionsEList(
        "-vof_interpolation", "Mixture rule of density and viscosity: linear (3.36) or arctan (3.52)", NULL,
        kInterpolationNames, 2, kInterpolationNames[interpolation], &interpolation, NULL));
    PetscCall(PetscOptionsReal("-vof_interpolation_steepness", "Steepness N of the arctan rule [-]", NULL,
                               mix.interpolation.steepness, &mix.interpolation.steepness, NULL));
    PetscCall(PetscOptionsReal("-vof_interpolation_shift",
                               "Shift M of the arctan rule, steepest at c = 0.5 + M, in (-0.5, 0.5) [-]",
                               NULL, mix.interpolation.shift, &mix.interpolation.shift, NULL));
    PetscCall(PetscOptionsReal("-vof_interpolation_reference_size",
                               "Scale N with the cell size, N dx/dx_ref (3.54); 0: N as given [m]", NULL,
                               dxRef, &dxRef, NULL));
    PetscCall(PetscOptionsReal(
        "-vof_courant_fraction_min",
        ("Cells with less " + m->phase_ +
         " than this set no Courant step (-holdfast_cfl_max), so that a dilute film running ahead of the "
         "front does not hold the step back; 0: every cell [-]")
            .c_str(),
        NULL, m->courantFractionMin_, &m->courantFractionMin_, NULL));
  }
  if (granular) {
    PetscCall(PetscOptionsReal("-granular_density", "Density of the soil [kg/m^3]", NULL, mix.densityHeavy,
                               &mix.densityHeavy, NULL));
  }
  PetscOptionsEnd();
  PetscCheck(!gravitySet || ng == dim, comm, PETSC_ERR_ARG_SIZ, "-flow_gravity needs %d components, got %d",
             dim, (int)ng);
  for (int k = 0; k < dim; ++k)
    PetscCheck(std::isfinite(m->body_.gravity.g[k]), comm, PETSC_ERR_ARG_OUTOFRANGE,
               "-flow_gravity must be finite");
  PetscCheck(!levelSet || std::isfinite(m->icLevel_), comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-ic_%s_level must be finite [m]", m->phase_.c_str());
  PetscCheck(!levelSet || m->body_.gravity.magnitude() > 0, comm, PETSC_ERR_ARG_INCOMP,
             "-ic_%s_level is a height against gravity, and -flow_gravity is zero", m->phase_.c_str());
  { // the floor: the lowest corner of the bounding box against gravity
    m->floor_ = 1e300;
    for (int corner = 0; corner < (1 << dim); ++corner) {
      double x[3];
      for (int k = 0; k < dim; ++k) x[k] = (corner >> k) & 1 ? mesh.upper[k] : mesh.lower[k];
      m->floor_ = std::min(m->floor_, m->body_.gravity.height(x));
    }
  }
  PetscCheck(!heapSet || nheap == 3, comm, PETSC_ERR_ARG_SIZ, "-ic_%s_heap needs h_max,s,x_c, got %d numbers",
             m->phase_.c_str(), (int)nheap);
  PetscCheck(!heapSet || dim == 2, comm, PETSC_ERR_SUP, "-ic_%s_heap is a two-dimensional heap",
             m->phase_.c_str());
  PetscCheck(!heapSet ||
                 (std::isfinite(heap[0]) && std::isfinite(heap[1]) && heap[1] >= 0 && std::isfinite(heap[2])),
             comm, PETSC_ERR_ARG_OUTOFRANGE, "-ic_%s_heap: h_max and x_c must be finite [m] and s >= 0 [1/m]",
             m->phase_.c_str());
  PetscCheck(!heapSet || (m->body_.gravity.axis() == dim - 1 && m->body_.gravity.g[dim - 1] < 0), comm,
             PETSC_ERR_ARG_INCOMP, "-ic_%s_heap measures heights along x2 and needs gravity along -x2",
             m->phase_.c_str());
  if (heapSet) m->icHeap_.assign(heap, heap + 3);
  mix.interpolation.kind = (InterpolationKind)interpolation;
  PetscCheck(mix.interpolation.steepness > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-vof_interpolation_steepness must be positive");
  PetscCheck(std::fabs(mix.interpolation.shift) < 0.5, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-vof_interpolation_shift must lie in (-0.5, 0.5), got %g", mix.interpolation.shift);
  PetscCheck(m->courantFractionMin_ >= 0 && m->courantFractionMin_ < 1, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-vof_courant_fraction_min must lie in [0, 1)");
  PetscCheck(dxRef >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-vof_interpolation_reference_size must be >= 0 [m]");
  if (dxRef > 0) { // (3.54) with the mesh's smallest cell size
    double local = 1e300, dx;
    for (PetscInt c = 0; c < mesh.numCells; ++c)
      local = std::min(local, std::pow(mesh.cells[c].volume, 1.0 / dim));
    PetscCallMPI(MPI_Allreduce(&local, &dx, 1, MPI_DOUBLE, MPI_MIN, comm));
    mix.interpolation.steepness *= dx / dxRef;
  }

  PetscCheck(mix.density > 0 && mix.densityHeavy > 0 && mix.densityLight > 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "Densities must be positive [kg/m^3]");
  PetscCheck(mix.viscosity > 0 && mix.viscosityHeavy > 0 && mix.viscosityLight > 0, comm,
             PETSC_ERR_ARG_OUTOFRANGE, "Viscosities must be positive [Pa s]");
  PetscCheck(m->upwind_.velocityScale >= 0, comm, PETSC_ERR_ARG_OUTOFRANGE,
             "-flow_upwind_smoothing must be >= 0");
  if (!hasBoxes) nbox = 0;
  PetscCheck(!freeSurface || nbox % (2 * dim) == 0, comm, PETSC_ERR_ARG_SIZ,
             "%s needs %d numbers (min,max per direction) per box, got %" PetscInt_FMT, icBoxOption.c_str(),
             2 * dim, nbox);
  m->icWaterBoxes_.assign(boxes, boxes + nbox);
  // The hydrostatic start from boxes measures depth along the last axis.
  const char *phase = m->phase_.c_str();
  PetscCheck(!freeSurface || !hydro || nbox == 0 ||
                 (m->body_.gravity.axis() == dim - 1 && m->body_.gravity.g[dim - 1] < 0) ||
                 m->body_.gravity.magnitude() == 0,
             comm, PETSC_ERR_ARG_INCOMP,
             "A hydrostatic start from %s needs gravity along -%c; give the initial %s by -ic_%s_level, or "
             "-ic_hydrostatic 0",
             icBoxOption.c_str(), "xyz"[dim - 1], phase, phase);
  m->icHydrostatic_ = hydro;
  {
    const double nu = freeSurface ? mix.viscosityHeavy / mix.densityHeavy : mix.viscosity / mix.density;
    PetscCall(m->porous_.create(comm, dim, nu, 9.81, regions));
    PetscCall(m->porous_.checkRegions(comm, mesh.cells, regions));
    PetscCheck(!m->porous_.active() || !mms, comm, PETSC_ERR_ARG_INCOMP,
               "-mms verifies clear fluid; use -porous_formulation none");
  }
  if (mms) {
    m->mms_.active = true;
    m->mms_.unsteady = mms == 2;
    m->mms_.density = mix.density;
    PetscCheck(!freeSurface, comm, PETSC_ERR_ARG_INCOMP, "-mms needs -holdfast_physics navier-stokes");
    PetscCheck(m->mms_.viscosity > 0, comm, PETSC_ERR_ARG_OUTOFRANGE, "-mms_viscosity must be positive");
  }
  // The stress model, then momentum and its sources.
  if (mms)
    m->stress_ = std::make_unique<ManufacturedStress>(&m->mms_);
  else if (granular) {
    PetscCall(DruckerPragerStress::create(comm, m->layout_, &m->mix_, &m->stress_));
    m->layout_.viscoplastic = true;
  } else
    m->stress_ = std::make_unique<NewtonianMixtureStress>(&m->mix_);
  m->stress_->faceRule = (FaceViscosityKind)faceViscosity;
  PetscCall(MomentumTerm::create(comm, m->layout_, &m->mix_, &m->porous_, m->stress_.get(), &term));
  m->terms_.push_back(std::move(term));
  if (m->porous_.active()) m->terms_.push_back(PorousResistanceTerm::create(m->layout_, &m->porous_));
  if (mms) m->terms_.push_back(ManufacturedSourceTerm::create(dim, &m->mms_));
  { // a rolling hold: its body force in the balanced differences, its Coriolis force in momentum, its hull
    MixtureFlow *flow = m.get();
    auto contents = [flow, &mesh, comm](const double *axis, HoldContents *hold) -> PetscErrorCode {
      double local[3] = {0, 0, 0}, global[3], U[kMaxComponents];
      for (PetscInt c = 0; c < mesh.numCells; ++c) {
        if (mesh.level[c]) continue;
        const CellGeom &cell = mesh.cells[c];
        flow->initialState(cell, U);
        const double dm = flow->mix_.rho(flow->heavy(U)) * cell.volume,
                     r[2] = {cell.x[0] - axis[0], cell.x[1] - axis[1]};
        local[0] += dm;
        local[1] += dm * r[1];
        local[2] += dm * (r[0] * r[0] + r[1] * r[1]);
      }
      PetscCallMPI(MPI_Allreduce(local, global, 3, MPI_DOUBLE, MPI_SUM, comm));
      *hold = {global[0], global[1] / global[0], global[2]};
      return 0;
    };
    PetscCall(CreateRollingFrame(comm, &m->layout_, m->body_.gravity, contents, &m->body_.frame, &m->terms_,
                                 &m->roll_));
  }

  PetscCall(ReadBoundaryConditions(comm, regions, dim, m->mms_.active, &m->bcs_));
  bool anyPressure = false;
  for (const BoundaryCondition &bc : m->bcs_) anyPressure = anyPressure || bc.fixesPressure();
  PressureLevel &pl = m->level_;
  pl.kind = levelSetByUser ? (PressureLevelKind)level
                           : (anyPressure ? PressureLevelKind::Boundary : PressureLevelKind::Pin);
  PetscCheck(!anyPressure || pl.kind == PressureLevelKind::Boundary, comm, PETSC_ERR_ARG_INCOMP,
             "-flow_pressure_level %s: an outlet already fixes the pressure level",
             kPressureLevelNames[level]);
  PetscCheck(anyPressure || pl.kind != PressureLevelKind::Boundary, comm, PETSC_ERR_ARG_INCOMP,
             "-flow_pressure_level boundary: no boundary of this mesh fixes the pressure (no outlet)");
  pl.dim = dim;
  pl.rhoRef = mix.twoPhase ? mix.densityHeavy : mix.density;
  if (pl.kind == PressureLevelKind::Mean) {
    double local[2] = {0, 0}, global[2];
    for (PetscInt c = 0; c < mesh.numCells; ++c)
      if (mesh.level[c] == 0) {
        local[0] += mesh.cells[c].volume;
        local[1] += 1;
      }
    PetscCallMPI(MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_SUM, comm));
    pl.meanVolume = global[0] / global[1];
    m->terms_.push_back(PressureLevelTerm::create(&m->layout_, pl));
  }
  for (const auto &t : m->terms_) {
    m->termDerived_.push_back(t->derivedFields().size());
    const unsigned k = t->kernels();
    for (auto [bit, list] : {std::make_pair(FlowTerm::kBoundaryValues, &m->boundaryValueTerms_),
                             std::make_pair(FlowTerm::kFaceFlux, &m->faceTerms_),
                             std::make_pair(FlowTerm::kCellResidual, &m->cellTerms_),
                             std::make_pair(FlowTerm::kCellGlobal, &m->cellGlobalTerms_),
                             std::make_pair(FlowTerm::kBoundaryGlobal, &m->boundaryGlobalTerms_),
                             std::make_pair(FlowTerm::kGlobal, &m->globalTerms_)})
      if (k & bit) list->push_back(t.get());
  }
  m->regions_ = regions;
  { // the regions with boundary faces (a wall, not a volume), on any rank
    std::vector<int> local(regions.size(), 0);
    for (const FaceGeom &f : mesh.faces)
      if (f.right < 0 && f.region >= 0) local[f.region] = 1;
    m->boundaryRegion_.assign(regions.size(), 0);
    PetscCallMPI(
        MPI_Allreduce(local.data(), m->boundaryRegion_.data(), (int)regions.size(), MPI_INT, MPI_MAX, comm));
  }
  m->setMonitors();
  *physics = std::move(m);
  return 0;
}

void MixtureFlow::setMonitors() {
  int next = (int)flowMonitors().size();
  const int plastic = layout_.indexOf("plastic_strain");
  const bool hold = body_.frame != nullptr || layout_.find(FieldRole::Displacement) >= 0 || plastic >= 0;
  if (ic_ >= 0 && hold) {
    mon_.cog = next;
    next += 2;
  }
  const int d = layout_.find(FieldRole::Displacement);
  if (d >= 0) {
    mon_.displacementField = layout_.fields[d].offset;
    mon_.displacement = next++;
    for (size_t t = 0; t < terms_.size() && mon_.strainDerived < 0; ++t) { // the term that writes it
      const std::vector<std::string> names = terms_[t]->derivedFields();
      for (size_t k = 0; k < names.size(); ++k)
        if (names[k] == "strain_norm" && names.size() <= kMaxTermDerived) {
          mon_.strainTerm = (int)t;
          mon_.strainDerived = (int)k;
        }
    }
    if (mon_.strainDerived >= 0) mon_.strain = next++;
  }
  if (plastic >= 0) {
    mon_.plasticField = layout_.fields[plastic].offset;
    mon_.plastic = next++;
  }
  mon_.wall.assign(bcs_.size(), -1);
  for (size_t r = 0; r < bcs_.size() && hold; ++r)
    if (bcs_[r].kind == BoundaryKind::Wall && boundaryRegion_[r]) mon_.wall[r] = next++;
  if (body_.frame) {
    mon_.moment = next++;
    mon_.angle = next;
    next += 2;
  }
}

void MixtureFlow::initialState(const CellGeom &cell, double *U) const {
  const int nc = layout_.components;
  for (int k = 0; k < nc; ++k) U[k] = 0.0;
  if (mms_.active) {
    mms_.exact(cell.x, 0.0, dim_, U, &U[ip_]);
    return;
  }
  // a superficial (Darcy) velocity, like the inlets'
  const double scale = porous_.active() ? porous_.fromSuperficial(porous_.at(cell).porosity) : 1.0;
  for (int k = 0; k < dim_; ++k) U[k] = scale * icVelocity_[k];
  double c = 0;
  if (ic_ >= 0) {
    for (size_t b = 0; b < icWaterBoxes_.size(); b += 2 * dim_) {
      bool inside = true;
      for (int k = 0; k < dim_; ++k)
        inside = inside && cell.x[k] >= icWaterBoxes_[b + 2 * k] && cell.x[k] <= icWaterBoxes_[b + 2 * k + 1];
      if (inside) c = 1.0;
    }
    if (body_.gravity.height(cell.x) <= icLevel_) c = 1.0;
    if (!icHeap_.empty()) { // the part of a square cell of the same area below the surface: no staircase
      const double side = std::sqrt(cell.volume);
      c = std::max(c, std::clamp((heapTop(cell.x) - cell.x[1]) / side + 0.5, 0.0, 1.0));
    }
    U[ic_] = c;
  }
  if (icHydrostatic_) {
    // Hydrostatic pressure of the initial water (soil), zero at its surface (air weight neglected).
    const double h = std::max(surfaceAbove(cell.x), icLevel_) - body_.gravity.height(cell.x);
    U[ip_] = ic_ >= 0 && h > 0 && c > 0 ? mix_.densityHeavy * body_.gravity.magnitude() * h : 0.0;
  }
}

double MixtureFlow::surfaceAbove(const double *x) const {
  double top = -1e300;
  for (size_t b = 0; b < icWaterBoxes_.size(); b += 2 * dim_) {
    bool over = true; // the box's horizontal extent holds x
    for (int k = 0; k < dim_ - 1; ++k)
      over = over && x[k] >= icWaterBoxes_[b + 2 * k] && x[k] <= icWaterBoxes_[b + 2 * k + 1];
    if (over) top = std::max(top, icWaterBoxes_[b + 2 * dim_ - 1]);
  }
  if (!icHeap_.empty()) top = std::max(top, heapTop(x));
  return top;
}

bool MixtureFlow::exactSolution(const double *x, double t, double *U) const {
  if (!mms_.active) return false;
  mms_.exact(x, t, dim_, U, &U[ip_]);
  return true;
}

bool MixtureFlow::transportVelocity(const CellGeom &cell, const double *U, double *v) const {
  if (ic_ >= 0 && U[ic_] < courantFractionMin_) return false;
  const double pore = porous_.active() ? porous_.toInterstitial(porous_.at(cell).porosity) : 1.0;
  for (int k = 0; k < dim_; ++k) v[k] = pore * U[k];
  return true;
}

std::vector<Monitor> MixtureFlow::flowMonitors() const {
  std::vector<Monitor> m = {{"kinetic_energy_J", Monitor::Sum}, {"max_speed_m_s", Monitor::Max}};
  if (ic_ >= 0) {
    m.push_back({phase_ + "_volume_m3", Monitor::Sum});
    m.push_back({"air_volume_m3", Monitor::Sum});
    m.push_back({"min_" + phase_, Monitor::Min});
    m.push_back({"max_" + phase_, Monitor::Max});
    m.push_back({"front_m", Monitor::Max});
  }
  return m;
}

std::vector<Monitor> MixtureFlow::monitors() const {
  std::vector<Monitor> m = flowMonitors();
  // The cargo of a hold: its centre of gravity (a uniform density: of its volume), its largest
  // displacement and strain; the force of everything inside on each wall, and its moment about the roll axis.
  if (mon_.cog >= 0) {
    const int volume = 2; // phase_ + "_volume_m3" in flowMonitors
    m.push_back({phase_ + "_cog_x_m", Monitor::Sum, false, volume});
    m.push_back({phase_ + "_cog_y_m", Monitor::Sum, false, volume});
  }
  if (mon_.displacement >= 0) m.push_back({"max_displacement_m", Monitor::Max});
  if (mon_.strain >= 0) m.push_back({"max_strain_norm", Monitor::Max});
  if (mon_.plastic >= 0) m.push_back({"max_plastic_strain", Monitor::Max});
  for (size_t r = 0; r < mon_.wall.size(); ++r)
    if (mon_.wall[r] >= 0) m.push_back({"normal_force_" + regions_[r] + "_N", Monitor::Sum, true});
  if (mon_.moment >= 0) m.push_back({"heeling_moment_Nm", Monitor::Sum, true});
  if (mon_.angle >= 0) {
    m.push_back({"roll_angle_deg", Monitor::Max});
    m.push_back({"roll_rate_deg_s", Monitor::Max});
  }
  return m;
}

std::vector<std::string> MixtureFlow::derivedFields() const {
  std::vector<std::string> names = stress_->derivedFields();
  for (const auto &t : terms_)
    for (const std::string &n : t->derivedFields()) names.push_back(n);
  return names;
}

void MixtureFlow::cellDerived(const CellGeom &cell, const double *U, const double *Q, double time,
                              double *out) const {
  // the stress model's (the plastic strain rate and the viscosity), then the terms' (strain norms)
  stress_->cellDerived(cell, U, Q, time, out);
  out += stress_->derivedFields().size();
  for (size_t i = 0; i < terms_.size(); ++i) {
    terms_[i]->cellDerived(U, Q, out);
    out += termDerived_[i];
  }
}

void MixtureFlow::cellMonitors(const CellGeom &cell, const double *U, const double *Q, const double *G,
                               double time, double *v) const {
  // Physical quantities: the pore velocity and the fluid volume n V.
  const double n = porous_.active() ? porous_.at(cell).porosity : 1.0;
  const double pore = porous_.active() ? porous_.toInterstitial(n) : 1.0;
  double u2 = 0;
  for (int k = 0; k < dim_; ++k) u2 += pore * pore * U[k] * U[k];
  const double c = ic_ >= 0 ? U[ic_] : 0.0;
  v[0] = 0.5 * mix_.rho(c) * u2 * n * cell.volume;
  v[1] = std::sqrt(u2);
  if (ic_ >= 0) {
    v[2] = c * n * cell.volume;
    v[3] = (1 - c) * n * cell.volume;
    v[4] = c;
    v[5] = c;
    // Surge front (run-out): farthest cell of the floor layer holding mostly water (soil).
    const double h = std::pow(cell.volume, 1.0 / dim_);
    v[6] = (c >= 0.5 && body_.gravity.height(cell.x) - floor_ < 0.75 * h) ? cell.x[0] : -1e300;
  }
  if (mon_.cog >= 0) {
    v[mon_.cog] = c * n * cell.volume * cell.x[0];
    v[mon_.cog + 1] = c * n * cell.volume * cell.x[1];
  }
  if (mon_.displacement >= 0) {
    double u2 = 0;
    for (int k = 0; k < dim_; ++k) u2 += U[mon_.displacementField + k] * U[mon_.displacementField + k];
    v[mon_.displacement] = std::sqrt(u2);
  }
  if (mon_.angle >= 0) {
    const RollState<double> roll = roll_.roll.at(G, time);
    v[mon_.angle] = roll.angle * 180 / M_PI;
    v[mon_.angle + 1] = roll.rate * 180 / M_PI;
  }
  // the strain inside the cargo only: at its surface c_S v makes it spurious (thesis 6.3.2)
  if (mon_.strain >= 0) {
    double derived[kMaxTermDerived];
    if (c >= 0.5) terms_[mon_.strainTerm]->cellDerived(U, Q, derived);
    v[mon_.strain] = c >= 0.5 ? derived[mon_.strainDerived] : 0.0;
  }
  if (mon_.plastic >= 0) v[mon_.plastic] = c >= 0.5 ? U[mon_.plasticField] : 0.0;
}

void MixtureFlow::faceMonitors(const FaceGeom &f, const CellGeom &c, const double *UP, const double *QP,
                               const double *G, const StepContext &ctx, double *v) const {
  if (mon_.wall.empty() || mon_.wall[f.region] < 0) return;
  // the wall's share of the discrete momentum balance: the face's stress flux and its pressure
  double UB[kMaxComponents], F[kMaxComponents] = {0};
  const FlowFace<double> fc = boundaryFace(f, c, UP, QP, G, ctx, UB, F);
  double force[3], normal = 0;
  WallForce(fc, (const double *)F, iv_, ip_, dim_, force);
  for (int k = 0; k < dim_; ++k) normal += force[k] * f.n[k];
  v[mon_.wall[f.region]] = normal;
  if (mon_.moment >= 0) v[mon_.moment] = MomentAbout(roll_.centre, f.x, force);
}

} // namespace holdfast
