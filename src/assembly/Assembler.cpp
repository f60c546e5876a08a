#include "holdfast/Assembler.hpp"
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace holdfast {

namespace {

// Inverse of a symmetric positive (semi-)definite dim x dim matrix, lightly regularised so that a
// direction without neighbours (a one-cell-thick channel) gets a zero gradient instead of a NaN.
void invertSymmetric(int dim, double *M, double *Minv) {
  double tr = 0;
  for (int k = 0; k < dim; ++k) tr += M[k * dim + k];
  for (int k = 0; k < dim; ++k) M[k * dim + k] += 1e-10 * tr / dim;
  if (dim == 2) {
    const double det = M[0] * M[3] - M[1] * M[2];
    Minv[0] = M[3] / det;
    Minv[1] = -M[1] / det;
    Minv[2] = -M[2] / det;
    Minv[3] = M[0] / det;
  } else {
    const double a = M[0], b = M[1], c = M[2], d = M[3], e = M[4], f = M[5], g = M[6], h = M[7], i = M[8];
    const double A = e * i - f * h, B = -(d * i - f * g), C = d * h - e * g;
    const double det = a * A + b * B + c * C;
    Minv[0] = A / det;
    Minv[3] = B / det;
    Minv[6] = C / det;
    Minv[1] = -(b * i - c * h) / det;
    Minv[4] = (a * i - c * g) / det;
    Minv[7] = -(a * h - b * g) / det;
    Minv[2] = (b * f - c * e) / det;
    Minv[5] = -(a * f - c * d) / det;
    Minv[8] = (a * e - b * d) / det;
  }
}

// Local dense block of a face or cell contribution: rows = nc equations of one cell, columns =
// every unknown of a small list of cells, and the ng global unknowns.
// Its cells are a face's two cells and their neighbours, or a cell and its neighbours (Assembler::BlockPlan).
struct Block {
  const PetscInt *cells = nullptr;
  size_t count = 0;
  std::vector<double> values;  // row-major nc x (count * nc)
  std::vector<double> globals; // row-major nc x ng
  int nc = 0, ng = 0;
  // the cells, each once, and all entries zero
  void reset(int ncomp, int nglobal, const PetscInt *blockCells, size_t n) {
    nc = ncomp;
    ng = nglobal;
    cells = blockCells;
    count = n;
    values.assign((size_t)nc * count * nc, 0.0);
    globals.assign((size_t)nc * ng, 0.0);
  }
  int position(PetscInt cell) const {
    size_t i = 0;
    while (cells[i] != cell) ++i; // the block holds every cell its contribution reads
    return (int)i;
  }
  double &at(int row, int pos, int comp) { return values[((size_t)row * count + pos) * nc + comp]; }
  double &global(int row, int k) { return globals[(size_t)row * ng + k]; }
};

// rows (NC of them, width apart) += sign * block (NC x count * NC), the block's cell s at place[s] of the
// rows. The number of components known at compile time lets the compiler unroll the loops (NC = 0: any
// number, nc).
template <int NC>
void AddBlockT(int nc, double *rows, size_t width, const double *block, size_t count, const uint32_t *place,
               double sign) {
  const int n = NC > 0 ? NC : nc;
  for (int r = 0; r < n; ++r) {
    double *row = rows + r * width;
    const double *b = block + (size_t)r * count * n;
    for (size_t s = 0; s < count; ++s) {
      double *d = row + (size_t)place[s] * n;
      const double *v = b + s * n;
      for (int j = 0; j < n; ++j) d[j] += sign * v[j];
    }
  }
}

void AddBlock(int nc, double *rows, size_t width, const double *block, size_t count, const uint32_t *place,
              double sign) {
  using Add = void (*)(int, double *, size_t, const double *, size_t, const uint32_t *, double);
  static constexpr Add kAdd[] = {AddBlockT<0>, AddBlockT<1>, AddBlockT<2>, AddBlockT<3>, AddBlockT<4>,
                                 AddBlockT<5>, AddBlockT<6>, AddBlockT<7>, AddBlockT<8>};
  kAdd[nc < 9 ? nc : 0](nc, rows, width, block, count, place, sign);
}

// -log_view events: where the Jacobian's time goes.
PetscLogEvent kGradientAD = 0, kFluxAD = 0, kInsert = 0;
void RegisterEvents() {
  if (kGradientAD) return;
  PetscClassId id;
  PetscClassIdRegister("holdfast", &id);
  PetscLogEventRegister("HfGradientAD", id, &kGradientAD);
  PetscLogEventRegister("HfFluxAD", id, &kFluxAD);
  PetscLogEventRegister("HfMatInsert", id, &kInsert);
}

} // namespace

Assembler::Assembler(Mesh &mesh, Physics &physics)
    : mesh_(mesh), phys_(physics), dim_(mesh.dim), nc_(physics.layout().components),
      nq_(physics.numGradients()) {}

PetscErrorCode Assembler::setUp() {
  RegisterEvents();
  DM dm = mesh_.dm;
  const PetscInt n = mesh_.numCells;
  PetscSection local, global;
  PetscCall(DMGetLocalSection(dm, &local));
  PetscCall(DMGetGlobalSection(dm, &global));
  PetscInt rstart;
  {
    Vec g;
    PetscCall(DMGetGlobalVector(dm, &g));
    PetscCall(VecGetOwnershipRange(g, &rstart, NULL));
    PetscCall(DMRestoreGlobalVector(dm, &g));
  }
  localIndex_.resize(n);
  ownedIndex_.assign(n, -1);
  for (PetscInt c = 0; c < n; ++c) {
    PetscInt off, goff;
    PetscCall(PetscSectionGetOffset(local, c, &off));
    PetscCall(PetscSectionGetOffset(global, c, &goff));
    localIndex_[c] = off;
    if (mesh_.level[c] == 0) ownedIndex_[c] = goff - rstart;
  }
  ng_ = phys_.layout().globals;
  follower_.assign(nc_, 0);
  for (const FieldInfo &fi : phys_.layout().fields)
    for (int k = 0; k < fi.components && !fi.global(); ++k) follower_[fi.offset + k] = fi.follower;
  neighbours_.assign(n, {});
  minv_.assign((size_t)n * nq_ * dim_ * dim_, 0.0);
  for (PetscInt c = 0; c < n; ++c) {
    if (mesh_.level[c] <= 1) {
      std::vector<double> M((size_t)nq_ * dim_ * dim_, 0.0);
      for (int id : mesh_.cellFaces[c]) {
        const FaceGeom &f = mesh_.faces[id];
        const double w = 1.0 / (f.dist * f.dist);
        if (f.right >= 0) neighbours_[c].push_back(f.left == c ? f.right : f.left);
        for (int q = 0; q < nq_; ++q) {
          if (f.right < 0 && !phys_.boundaryInGradient(q, f.region)) continue;
          for (int a = 0; a < dim_; ++a)
            for (int b = 0; b < dim_; ++b) M[(q * dim_ + a) * dim_ + b] += w * f.d[a] * f.d[b];
        }
      }
      for (int q = 0; q < nq_; ++q)
        invertSymmetric(dim_, &M[q * dim_ * dim_], &minv_[((size_t)c * nq_ + q) * dim_ * dim_]);
    }
  }
  Q_.assign((size_t)n * nq_ * dim_, 0.0);
  dQRow_.assign((size_t)n * nq_ * dim_ + 1, 0);
  // The AD seeds of a face (both cells' unknowns and gradients) and of a cell's gradients (itself and
  // its neighbours) choose the derivative type, the same on every rank.
  unsigned long localMax = 0, maxNeighbours;
  for (PetscInt c = 0; c < n; ++c) localMax = std::max(localMax, (unsigned long)neighbours_[c].size());
  PetscCallMPI(MPI_Allreduce(&localMax, &maxNeighbours, 1, MPI_UNSIGNED_LONG, MPI_MAX,
                             PetscObjectComm((PetscObject)dm)));
  // A face is differentiated with respect to the gradients its flux reads only (Physics::fluxReadsGradient),
  // a cell with respect to all of its own.
  fluxGradients_.clear();
  cellGradients_.clear();
  for (int m = 0; m < nq_ * dim_; ++m) {
    cellGradients_.push_back(m);
    if (phys_.fluxReadsGradient(m / dim_)) fluxGradients_.push_back(m);
  }
  maxNeighbours_ = (int)maxNeighbours;
  gradientSeeds_ = (int)(1 + maxNeighbours) * nc_ + ng_;
  PetscCall(PetscInfo(NULL, "holdfast: %d derivatives per cell's gradients\n", gradientSeeds_));

  {
    PetscInt nlocal;
    ISLocalToGlobalMapping l2g;
    PetscCall(PetscSectionGetStorageSize(local, &nlocal));
    PetscCall(DMGetLocalToGlobalMapping(dm, &l2g));
    globalDof_.resize(nlocal);
    for (PetscInt i = 0; i < nlocal; ++i) globalDof_[i] = i;
    PetscCall(ISLocalToGlobalMappingApply(l2g, nlocal, globalDof_.data(), globalDof_.data()));
  }
  // Jacobian stencil of each owned cell: itself, its neighbours and theirs, in the order of their global
  // numbers, so that a row of the row blocks is in the matrix's order.
  const auto byGlobal = [this](PetscInt a, PetscInt b) { return globalOrder(a, b); };
  stencil_.assign(n, {});
  rowOffset_.assign(n + 1, 0);
  for (PetscInt c = 0; c < n; ++c) {
    if (ownedIndex_[c] >= 0) {
      std::vector<PetscInt> &st = stencil_[c];
      st.assign(1, c);
      for (PetscInt a : neighbours_[c]) {
        st.push_back(a);
        for (PetscInt b : neighbours_[a]) st.push_back(b);
      }
      std::sort(st.begin(), st.end(), byGlobal);
      st.erase(std::unique(st.begin(), st.end()), st.end());
    }
    rowOffset_[c + 1] = rowOffset_[c] + stencil_[c].size() * nc_ * nc_;
  }
  ownedCells_.clear();
  ownedOrder_.assign(n, -1);
  for (PetscInt c = 0; c < n; ++c)
    if (ownedIndex_[c] >= 0) {
      ownedOrder_[c] = (PetscInt)ownedCells_.size();
      ownedCells_.push_back(c);
    }
  buildBlockPlans();
  G_.assign(2 * ng_, 0.0); // the globals, then their rates
  if (ng_ > 0) {
    PetscInt goff = 0;
    if (mesh_.globalHost >= 0) {
      PetscCall(PetscSectionGetOffset(local, mesh_.globalHost, &gLocal_));
      PetscCall(PetscSectionGetOffset(global, mesh_.globalHost, &goff));
      gOwned_ = goff - rstart;
    }
    PetscCallMPI(MPI_Bcast(&goff, 1, MPIU_INT, 0, PetscObjectComm((PetscObject)dm)));
    gIndex_ = goff;
  }
  // The columns of each owned cell's part of the global rows: the cell, and where a boundary face's part
  // reads its gradients, its neighbours too.
  std::vector<char> atBoundary(n, 0);
  for (const FaceGeom &f : mesh_.faces)
    if (f.right < 0) atBoundary[f.left] = 1;
  globalStencil_.assign(ownedCells_.size(), {});
  globalStencilOffset_.assign(ownedCells_.size() + 1, 0);
  for (size_t o = 0; o < ownedCells_.size(); ++o) {
    const PetscInt c = ownedCells_[o];
    std::vector<PetscInt> &st = globalStencil_[o];
    st.assign(1, c);
    if (ng_ > 0 && atBoundary[c]) st.insert(st.end(), neighbours_[c].begin(), neighbours_[c].end());
    std::sort(st.begin(), st.end());
    st.erase(std::unique(st.begin(), st.end()), st.end());
    globalStencilOffset_[o + 1] = globalStencilOffset_[o] + (size_t)ng_ * st.size() * nc_;
  }
  globalCoupling_ = rowOffset_[n];
  rowBlockSize_ =
      globalCoupling_ + ownedCells_.size() * nc_ * ng_ + globalStencilOffset_.back() + (size_t)ng_ * ng_;

  // Gauge cell: the owned cell nearest the lower corner of the domain, the same on any rank count.
  pinCell_ = -1;
  if (phys_.pinnedComponent() >= 0) {
    struct {
      double d;
      int rank;
    } mine = {1e300, 0}, best;
    PetscMPIInt rank;
    PetscCallMPI(MPI_Comm_rank(PetscObjectComm((PetscObject)dm), &rank));
    mine.rank = rank;
    PetscInt cand = -1;
    for (PetscInt c = 0; c < n; ++c) {
      if (mesh_.level[c]) continue;
      double d = 0;
      for (int k = 0; k < dim_; ++k) d += std::pow(mesh_.cells[c].x[k] - mesh_.lower[k], 2);
      if (d < mine.d) {
        mine.d = d;
        cand = c;
      }
    }
    PetscCallMPI(
        MPI_Allreduce(&mine, &best, 1, MPI_DOUBLE_INT, MPI_MINLOC, PetscObjectComm((PetscObject)dm)));
    if (best.rank == rank) pinCell_ = cand;
  }
  return 0;
}

PetscErrorCode Assembler::loadGlobals(const PetscScalar *U, const PetscScalar *Udot) {
  if (!ng_) return 0;
  for (int k = 0; k < ng_ && gLocal_ >= 0; ++k) {
    G_[k] = U[gLocal_ + k];
    G_[ng_ + k] = Udot ? Udot[gOwned_ + k] : 0.0;
  }
  PetscCallMPI(MPI_Bcast(G_.data(), 2 * ng_, MPI_DOUBLE, 0, PetscObjectComm((PetscObject)mesh_.dm)));
  return 0;
}

PetscErrorCode Assembler::globalValues(Vec U, std::vector<double> *G) const {
  G->assign(ng_, 0.0);
  if (!ng_) return 0;
  const PetscScalar *u;
  PetscCall(VecGetArrayRead(U, &u));
  for (int k = 0; k < ng_ && gOwned_ >= 0; ++k) (*G)[k] = u[gOwned_ + k];
  PetscCall(VecRestoreArrayRead(U, &u));
  PetscCallMPI(MPI_Bcast(G->data(), ng_, MPI_DOUBLE, 0, PetscObjectComm((PetscObject)mesh_.dm)));
  return 0;
}

void Assembler::gradients(const PetscScalar *U, const StepContext &ctx) {
  const PetscInt n = mesh_.numCells;
  const int qd = nq_ * dim_;
  std::vector<double> &acc = gradientSums_, delta(nq_);
  acc.assign((size_t)n * qd, 0.0); // kept between calls: no allocation per residual
  for (const FaceGeom &f : mesh_.faces) {
    const double w = 1.0 / (f.dist * f.dist);
    if (f.right >= 0)
      phys_.faceDifferences(f, mesh_.cells[f.left], mesh_.cells[f.right], cellState(U, f.left),
                            cellState(U, f.right), G_.data(), ctx, delta.data());
    else
      phys_.boundaryDifferences(f, mesh_.cells[f.left], cellState(U, f.left), G_.data(), ctx, delta.data());
    for (int s = 0; s < 2; ++s) {
      const PetscInt c = s ? f.right : f.left;
      if (c < 0 || mesh_.level[c] > 1) continue;
      for (int q = 0; q < nq_; ++q) {
        if (f.right < 0 && !phys_.boundaryInGradient(q, f.region)) continue;
        for (int k = 0; k < dim_; ++k) acc[(size_t)c * qd + q * dim_ + k] += w * f.d[k] * delta[q];
      }
    }
  }
  for (PetscInt c = 0; c < n; ++c) {
    if (mesh_.level[c] > 1) continue;
    for (int q = 0; q < nq_; ++q) {
      const double *Mi = &minv_[((size_t)c * nq_ + q) * dim_ * dim_];
      for (int a = 0; a < dim_; ++a) {
        double s = 0;
        for (int b = 0; b < dim_; ++b) s += Mi[a * dim_ + b] * acc[(size_t)c * qd + q * dim_ + b];
        Q_[(size_t)c * qd + q * dim_ + a] = s;
      }
    }
  }
}

template <class AD> void Assembler::gradientDerivatives(const PetscScalar *U, const StepContext &ctx) {
  const PetscInt n = mesh_.numCells;
  const int qd = nq_ * dim_;
  // Seeds: the cell's unknowns, its neighbours' (neighbour j at j * nc), the globals, in the same places for
  // every cell, so that each cell and face sets the values only (as in derivativesT).
  const int g0 = (int)(1 + maxNeighbours_) * nc_, nvar = g0 + ng_;
  std::vector<AD> UP(nc_), GA(ng_), delta(nq_), acc(qd);
  std::vector<std::vector<AD>> UN(maxNeighbours_ + 1, std::vector<AD>(nc_));
  for (int k = 0; k < nc_; ++k) UP[k] = AD(nvar, k, 0.0);
  for (size_t j = 1; j < UN.size(); ++j)
    for (int k = 0; k < nc_; ++k) UN[j][k] = AD(nvar, (int)j * nc_ + k, 0.0);
  for (int k = 0; k < ng_; ++k) GA[k] = AD(nvar, g0 + k, G_[k]);
  dQ_.clear(); // its capacity stays: no allocation per Jacobian
  for (PetscInt c = 0; c < n; ++c) {
    if (mesh_.level[c] > 1) {
      std::fill(&dQRow_[(size_t)c * qd + 1], &dQRow_[(size_t)(c + 1) * qd + 1], dQ_.size());
      continue;
    }
    const int seeded = (int)(1 + neighbours_[c].size()) * nc_; // the cell's and its neighbours' seeds
    const double *u = cellState(U, c);
    for (int k = 0; k < nc_; ++k) UP[k].val() = u[k];
    for (auto &a : acc) a = 0.0;
    int j = 0;
    for (int id : mesh_.cellFaces[c]) {
      const FaceGeom &f = mesh_.faces[id];
      const double w = 1.0 / (f.dist * f.dist);
      if (f.right >= 0) {
        ++j;
        const double *un = cellState(U, f.left == c ? f.right : f.left);
        std::vector<AD> &N = UN[j];
        for (int k = 0; k < nc_; ++k) N[k].val() = un[k];
        const CellGeom &cl = mesh_.cells[f.left], &cr = mesh_.cells[f.right];
        if (f.left == c)
          phys_.faceDifferences(f, cl, cr, UP.data(), N.data(), GA.data(), ctx, delta.data());
        else
          phys_.faceDifferences(f, cl, cr, N.data(), UP.data(), GA.data(), ctx, delta.data());
      } else
        phys_.boundaryDifferences(f, mesh_.cells[c], UP.data(), GA.data(), ctx, delta.data());
      for (int q = 0; q < nq_; ++q) {
        if (f.right < 0 && !phys_.boundaryInGradient(q, f.region)) continue;
        for (int k = 0; k < dim_; ++k) acc[q * dim_ + k] += w * f.d[k] * delta[q];
      }
    }
    for (int q = 0; q < nq_; ++q) {
      const double *Mi = &minv_[((size_t)c * nq_ + q) * dim_ * dim_];
      for (int a = 0; a < dim_; ++a) {
        AD s(nvar, 0.0);
        for (int b = 0; b < dim_; ++b) s += Mi[a * dim_ + b] * acc[q * dim_ + b];
        Q_[(size_t)c * qd + q * dim_ + a] = s.val();
        const double *dx = &s.fastAccessDx(0);
        for (int slot = 0, v = 0; v < seeded; ++slot)
          for (int k = 0; k < nc_; ++k, ++v)
            if (dx[v] != 0.0) dQ_.push_back({slot, k, dx[v]});
        for (int k = 0; k < ng_; ++k)
          if (dx[g0 + k] != 0.0) dQ_.push_back({-1, k, dx[g0 + k]});
        dQRow_[(size_t)c * qd + q * dim_ + a + 1] = dQ_.size();
      }
    }
  }
}

PetscErrorCode Assembler::residual(const StepContext &ctx, const PetscScalar *U, const PetscScalar *Udot,
                                   PetscScalar *F) {
  PetscCall(loadGlobals(U, Udot));
  gradients(U, ctx);
  const int qd = nq_ * dim_;
  for (PetscInt c = 0; c < mesh_.numCells; ++c)
    if (ownedIndex_[c] >= 0)
      for (int k = 0; k < nc_; ++k) F[ownedIndex_[c] + k] = 0.0;
  std::vector<double> flux(nc_), R(nc_);
  for (const FaceGeom &f : mesh_.faces) {
    const PetscInt L = f.left, Rr = f.right;
    const bool ownL = ownedIndex_[L] >= 0, ownR = Rr >= 0 && ownedIndex_[Rr] >= 0;
    if (!ownL && !ownR) continue;
    if (Rr >= 0)
      phys_.interiorFlux(f, mesh_.cells[L], mesh_.cells[Rr], cellState(U, L), cellState(U, Rr),
                         &Q_[(size_t)L * qd], &Q_[(size_t)Rr * qd], G_.data(), ctx, flux.data());
    else
      phys_.boundaryFlux(f, mesh_.cells[L], cellState(U, L), &Q_[(size_t)L * qd], G_.data(), ctx,
                         flux.data());
    for (int k = 0; k < nc_; ++k) {
      if (ownL) F[ownedIndex_[L] + k] += flux[k];
      if (ownR) F[ownedIndex_[Rr] + k] -= flux[k];
    }
  }
  for (PetscInt c = 0; c < mesh_.numCells; ++c) {
    if (ownedIndex_[c] < 0) continue;
    phys_.cellResidual(mesh_.cells[c], cellState(U, c), &Udot[ownedIndex_[c]], &Q_[(size_t)c * qd], G_.data(),
                       &G_[ng_], ctx, R.data());
    for (int k = 0; k < nc_; ++k) F[ownedIndex_[c] + k] += R[k];
  }
  if (ng_ > 0) { // the global rows: sums over the cells and boundary faces of all ranks, on the first
    std::vector<double> rg(ng_), sum(ng_, 0.0), total(ng_);
    for (PetscInt c : ownedCells_) {
      std::fill(rg.begin(), rg.end(), 0.0);
      phys_.cellGlobalResidual(mesh_.cells[c], cellState(U, c), G_.data(), ctx, rg.data());
      for (int k = 0; k < ng_; ++k) sum[k] += rg[k];
    }
    for (const FaceGeom &f : mesh_.faces) {
      if (f.right >= 0 || ownedIndex_[f.left] < 0) continue;
      std::fill(rg.begin(), rg.end(), 0.0);
      phys_.boundaryGlobalResidual(f, mesh_.cells[f.left], cellState(U, f.left), &Q_[(size_t)f.left * qd],
                                   G_.data(), ctx, rg.data());
      for (int k = 0; k < ng_; ++k) sum[k] += rg[k];
    }
    PetscCallMPI(MPI_Reduce(sum.data(), total.data(), ng_, MPI_DOUBLE, MPI_SUM, 0,
                            PetscObjectComm((PetscObject)mesh_.dm)));
    if (gOwned_ >= 0) { // and the part that is no sum, once
      std::fill(rg.begin(), rg.end(), 0.0);
      phys_.globalResidual(G_.data(), &G_[ng_], ctx, rg.data());
      for (int k = 0; k < ng_; ++k) F[gOwned_ + k] = total[k] + rg[k];
    }
  }
  if (pinCell_ >= 0) {
    const int ip = phys_.pinnedComponent();
    phys_.pinResidual(mesh_.cells[pinCell_], cellState(U, pinCell_), ctx, R.data());
    F[ownedIndex_[pinCell_] + ip] = R[ip];
  }
  return 0;
}

// Calls f with a value of the derivative type that holds n derivatives.
template <class F> PetscErrorCode WithDerivativeType(int n, F &&f) {
  if (n <= kNarrowDerivatives) return f(ADRealNarrow());
  if (n <= kMaxDerivatives) return f(ADReal());
  return f(ADRealWide());
}

PetscErrorCode Assembler::jacobian(const StepContext &ctx, PetscReal shift, const PetscScalar *U,
                                   const PetscScalar *Udot, Mat J, Mat P, Mat followers) {
  PetscCall(loadGlobals(U, Udot));
  PetscCall(PetscLogEventBegin(kGradientAD, 0, 0, 0, 0));
  PetscCall(WithDerivativeType(gradientSeeds_, [&](auto ad) -> PetscErrorCode {
    gradientDerivatives<decltype(ad)>(U, ctx);
    return 0;
  }));
  PetscCall(PetscLogEventEnd(kGradientAD, 0, 0, 0, 0));
  // With the followers split off, each matrix is one AD pass over its own columns: the followers' (whose
  // pass also gives the leaders' rows' derivatives by them, to check that they are zero) once a step, the
  // leaders' at every Newton iterate.
  if (split_ && followers) {
    rows_ = rowStorage();
    PetscCall(derivativesOf(Part::Followers, ctx, shift, U, Udot));
    PetscCall(PetscLogEventBegin(kInsert, 0, 0, 0, 0));
    PetscCall(checkFollowersUnread());
    PetscCall(assemble(followers));
    PetscCall(PetscLogEventEnd(kInsert, 0, 0, 0, 0));
  }
  if (!J && !P && (split_ || !followers)) return 0;
  // A serial matrix of the whole exact stencil holds the row blocks in its own value array, in their order:
  // the pass writes there, and the row blocks are never allocated. P is then summed from J's values.
  bool inPlace = false;
  if (J && !followers && !split_) PetscCall(holdsRowBlocks(J, &inPlace));
  if (inPlace)
    PetscCall(MatSeqAIJGetArray(J, &rows_));
  else
    rows_ = rowStorage();
  PetscCall(derivativesOf(split_ ? Part::Leaders : Part::All, ctx, shift, U, Udot));
  PetscCall(PetscLogEventBegin(kInsert, 0, 0, 0, 0));
  if (!split_ && followers) PetscCall(assemble(followers));
  if (split_) holdFollowerRows();
  if (J && !inPlace) PetscCall(assemble(J));
  if (P) PetscCall(assemble(P)); // its pattern sums the rest
  if (inPlace) PetscCall(MatSeqAIJRestoreArray(J, &rows_));
  if (compactMatrix_) PetscCall(compact_.assemble(compactMatrix_));
  PetscCall(PetscLogEventEnd(kInsert, 0, 0, 0, 0));
  return 0;
}

double *Assembler::rowStorage() {
  if (rowBlock_.size() != rowBlockSize_) rowBlock_.assign(rowBlockSize_, 0.0);
  return rowBlock_.data();
}

PetscErrorCode Assembler::seedsOf(Part part, Seeds *seeds) const {
  Seeds &sd = *seeds;
  sd.components.clear();
  sd.position.assign(nc_, -1);
  for (int k = 0; k < nc_; ++k)
    if (part == Part::All || (part == Part::Leaders) != (bool)follower_[k]) {
      sd.position[k] = (int)sd.components.size();
      sd.components.push_back(k);
    }
  sd.globals = part != Part::Followers;
  sd.rows.clear();
  for (int k = 0; k < nc_; ++k)
    if (part != Part::Leaders || !follower_[k]) sd.rows.push_back(k);
  const int qd = nq_ * dim_;
  std::vector<int> reads(qd, part == Part::All); // does gradient entry m depend on a seeded column
  if (part != Part::All) {
    for (PetscInt c = 0; c < mesh_.numCells; ++c)
      for (int m = 0; m < qd; ++m)
        for (size_t i = dQRow_[(size_t)c * qd + m]; i < dQRow_[(size_t)c * qd + m + 1] && !reads[m]; ++i)
          reads[m] = dQ_[i].slot >= 0 ? sd.position[dQ_[i].comp] >= 0 : sd.globals;
    PetscCallMPI(MPI_Allreduce(MPI_IN_PLACE, reads.data(), qd, MPI_INT, MPI_LOR,
                               PetscObjectComm((PetscObject)mesh_.dm)));
  }
  sd.flux.clear();
  sd.cell.clear();
  for (int m : fluxGradients_)
    if (reads[m]) sd.flux.push_back(m);
  for (int m : cellGradients_)
    if (reads[m]) sd.cell.push_back(m);
  const int nsc = (int)sd.components.size(), ngs = sd.globals ? ng_ : 0;
  sd.count = std::max(
      {2 * (nsc + (int)sd.flux.size()) + ngs, 2 * nsc + (int)sd.cell.size() + 2 * ngs, nsc + ngs, nc_});
  return 0;
}

PetscErrorCode Assembler::derivativesOf(Part part, const StepContext &ctx, PetscReal shift,
                                        const PetscScalar *U, const PetscScalar *Udot) {
  Seeds seeds;
  PetscCall(seedsOf(part, &seeds));
  PetscCall(PetscInfo(NULL, "holdfast: %s Jacobian, %d derivatives per local stencil\n",
                      part == Part::All       ? "the"
                      : part == Part::Leaders ? "the leaders'"
                                              : "the followers'",
                      seeds.count));
  return WithDerivativeType(seeds.count,
                            [&](auto ad) { return derivativesT<decltype(ad)>(ctx, shift, U, Udot, seeds); });
}

bool Assembler::holds(Part part, int r, int j, bool same) const {
  const bool fr = r >= 0 && follower_[r], fj = j >= 0 && follower_[j];
  switch (part) {
  case Part::All:
    return true;
  case Part::Leaders:
    return (!fr && !fj) || (fr && same);
  case Part::Followers:
    return fr && fj;
  }
  return true;
}

PetscErrorCode Assembler::checkFollowersUnread() const {
  const Layout &L = phys_.layout();
  auto fieldOf = [&](int k) -> const char * {
    for (const FieldInfo &fi : L.fields)
      if (!fi.global() && k >= fi.offset && k < fi.offset + fi.components) return fi.name.c_str();
    return "?";
  };
  int row = -2, col = -1; // a leader row (-1: a global's) that reads follower component col
  for (PetscInt c : ownedCells_) {
    const size_t width = stencil_[c].size() * nc_;
    const double *rows = &rows_[rowOffset_[c]];
    for (int r = 0; r < nc_ && row < -1; ++r)
      for (size_t e = 0; e < width && !follower_[r]; ++e)
        if (follower_[e % nc_] && rows[r * width + e] != 0.0) {
          row = r;
          col = (int)(e % nc_);
          break;
        }
  }
  const double *globalRow = &rows_[globalCoupling_ + ownedCells_.size() * nc_ * ng_];
  for (size_t e = 0; e < globalStencilOffset_.back() && row < -1; ++e)
    if (follower_[e % nc_] && globalRow[e] != 0.0) {
      row = -1;
      col = (int)(e % nc_);
    }
  PetscCheck(
      row < -1, PETSC_COMM_SELF, PETSC_ERR_ARG_INCOMP,
      "Field %s is a follower (solved after the others in each step), but the equation of %s reads it: "
      "-holdfast_followers coupled, or the model must not mark it a follower",
      fieldOf(col), row >= 0 ? fieldOf(row) : "the global unknowns");
  return 0;
}

void Assembler::holdFollowerRows() {
  double *cellGlobal = &rows_[globalCoupling_];
  for (size_t o = 0; o < ownedCells_.size(); ++o) {
    const PetscInt c = ownedCells_[o];
    const size_t width = stencil_[c].size() * nc_, p = stencilPosition(c, c);
    double *rows = &rows_[rowOffset_[c]];
    for (int r = 0; r < nc_; ++r) {
      if (!follower_[r]) continue;
      std::fill(rows + r * width, rows + (r + 1) * width, 0.0);
      rows[r * width + p * nc_ + r] = 1.0;
      std::fill(cellGlobal + (o * nc_ + r) * ng_, cellGlobal + (o * nc_ + r + 1) * ng_, 0.0);
    }
  }
}

// One AD pass by the seeded columns: a derivative by a column outside them is not computed (zero in
// the row blocks, or a partial sum that the part's matrix does not hold).
template <class AD>
PetscErrorCode Assembler::derivativesT(const StepContext &ctx, PetscReal shift, const PetscScalar *U,
                                       const PetscScalar *Udot, const Seeds &seeds) {
  const int qd = nq_ * dim_, nsc = (int)seeds.components.size();
  const std::vector<int> &comps = seeds.components, &rows = seeds.rows;
  std::fill(rows_, rows_ + rowBlockSize_, 0.0);
  // The compact block's entries: the direct derivatives of its component's rows by its component.
  const int cc = compact_.component(), cs = cc >= 0 ? seeds.position[cc] : -1;
  const bool compact = cs >= 0 && std::find(rows.begin(), rows.end(), cc) != rows.end();
  if (compact) compact_.zero();
  // The global-coupling blocks, in the tail of the row blocks (see createMatrix).
  double *cellGlobal = &rows_[globalCoupling_], *globalRow = cellGlobal + ownedCells_.size() * nc_ * ng_,
         *globalGlobal = globalRow + globalStencilOffset_.back();
  // d(global row g)/d(unknown j of cell s), in the part of owned cell o's stencil
  auto globalRowAt = [&](size_t o, int g, PetscInt s, int j) -> double & {
    const std::vector<PetscInt> &st = globalStencil_[o];
    const size_t p = std::lower_bound(st.begin(), st.end(), s) - st.begin();
    return globalRow[globalStencilOffset_[o] + ((size_t)g * st.size() + p) * nc_ + j];
  };
  Block blk;
  std::vector<AD> Fad(nc_), RG(ng_);
  std::vector<int> pos;
  auto resetBlock = [&](const BlockPlan &plan) { blk.reset(nc_, ng_, &blockCells_[plan.start], plan.count); };
  // The inputs of each kind of contribution are seeded once: their seeds are in the same places for every
  // face or cell, which then sets their values only (setValues). Assigning a fixed-length derivative type
  // anew would rewrite all of its derivatives, for every input of every face.
  // The globals seeded at g0, g0 + 1, ..., their rates (where a kernel reads them) at gd0, gd0 + 1, ...
  // (constants when the pass does not seed the globals), with their values, which hold for the whole pass.
  auto seedGlobals = [&](int nvar, int g0, int gd0, std::vector<AD> &GA, std::vector<AD> &GdA) {
    GA.resize(ng_);
    GdA.resize(ng_);
    for (int k = 0; k < ng_; ++k) {
      GA[k] = seeds.globals ? AD(nvar, g0 + k, G_[k]) : AD(G_[k]);
      GdA[k] = seeds.globals && gd0 >= 0 ? AD(nvar, gd0 + k, G_[ng_ + k]) : AD(G_[ng_ + k]);
    }
  };
  auto addGlobalColumns = [&](int g0, int gd0 = -1) {
    for (int r : rows)
      for (int k = 0; k < ng_ && seeds.globals; ++k)
        blk.global(r, k) += Fad[r].dx(g0 + k) + (gd0 >= 0 ? shift * Fad[r].dx(gd0 + k) : 0.0);
  };
  // The cell components seeded at k0 + their place among the seeded ones, the others constants.
  auto seedState = [&](int nvar, int k0, std::vector<AD> &A) {
    A.resize(nc_);
    for (int k = 0; k < nc_; ++k)
      A[k] = seeds.position[k] >= 0 ? AD(nvar, k0 + seeds.position[k], 0.0) : AD(0.0);
  };
  // The gradient entries seeded at k0, k0 + 1, ..., the others constants.
  auto seedGradients = [&](int nvar, int k0, const std::vector<int> &entries, std::vector<AD> &A) {
    A.assign(qd, AD(0.0));
    for (size_t e = 0; e < entries.size(); ++e) A[entries[e]] = AD(nvar, k0 + (int)e, 0.0);
  };
  auto setValues = [](std::vector<AD> &A, const double *v) {
    for (size_t k = 0; k < A.size(); ++k) A[k].val() = v[k];
  };
  const int nq = (int)seeds.flux.size(), nqc = (int)seeds.cell.size();
  // Interior faces: the left cell's unknowns, the right cell's, the gradients the flux reads of each, the
  // globals.
  const int gI = 2 * (nsc + nq), nvarI = gI + ng_;
  std::vector<AD> UL, UR, QL, QR, GI, GdI;
  seedState(nvarI, 0, UL);
  seedState(nvarI, nsc, UR);
  seedGradients(nvarI, 2 * nsc, seeds.flux, QL);
  seedGradients(nvarI, 2 * nsc + nq, seeds.flux, QR);
  seedGlobals(nvarI, gI, -1, GI, GdI);
  // Boundary faces: the cell's unknowns, the gradients the flux reads, the globals.
  const int gB = nsc + nq, nvarB = gB + ng_;
  std::vector<AD> UB, QB, GB, GdB;
  seedState(nvarB, 0, UB);
  seedGradients(nvarB, nsc, seeds.flux, QB);
  seedGlobals(nvarB, gB, -1, GB, GdB);
  // Cells: the unknowns, their rates, all gradients, the globals and their rates.
  const int gC = 2 * nsc + nqc, nvarC = gC + 2 * ng_;
  std::vector<AD> UC, UdC, QC, GC, GdC;
  seedState(nvarC, 0, UC);
  seedState(nvarC, nsc, UdC);
  seedGradients(nvarC, 2 * nsc, seeds.cell, QC);
  seedGlobals(nvarC, gC, gC + ng_, GC, GdC);
  // A cell's part of the global rows: its unknowns, the globals.
  std::vector<AD> UG, GG, GdG;
  seedState(nsc + ng_, 0, UG);
  seedGlobals(nsc + ng_, nsc, -1, GG, GdG);
  // Adds d(contribution)/d(gradients of c) * d(gradients of c)/d(seeded unknowns, globals) to the block.
  // entries: the gradient entries seeded, at seed0, seed0 + 1, ...
  auto chainGradients = [&](PetscInt c, int seed0, const std::vector<int> &entries) {
    const size_t ns = 1 + neighbours_[c].size();
    pos.resize(ns);
    pos[0] = blk.position(c);
    for (size_t s = 1; s < ns; ++s) pos[s] = blk.position(neighbours_[c][s - 1]);
    for (int r : rows)
      for (size_t e = 0; e < entries.size(); ++e) {
        const double a = Fad[r].dx(seed0 + (int)e);
        if (a == 0.0) continue;
        const size_t m = (size_t)c * qd + entries[e];
        for (size_t i = dQRow_[m]; i < dQRow_[m + 1]; ++i) {
          const GradientDerivative &d = dQ_[i];
          if (d.slot < 0) {
            if (seeds.globals) blk.global(r, d.comp) += a * d.value;
          } else if (seeds.position[d.comp] >= 0)
            blk.at(r, pos[d.slot], d.comp) += a * d.value;
        }
      }
  };
  // Adds sign * block to the rows of owned cell c, kept densely over c's stencil (and the globals'
  // columns) until the end; place: the block's cells' places in c's stencil.
  const bool whole = nsc == nc_ && (int)rows.size() == nc_;
  auto insert = [&](PetscInt c, double sign, const uint32_t *place) -> PetscErrorCode {
    if (ownedIndex_[c] < 0) return 0;
    const size_t width = stencil_[c].size() * nc_;
    double *rowsOfC = &rows_[rowOffset_[c]];
    if (whole)
      AddBlock(nc_, rowsOfC, width, blk.values.data(), blk.count, place, sign);
    else
      for (size_t s = 0; s < blk.count; ++s)
        for (int r : rows)
          for (int j : comps) rowsOfC[r * width + place[s] * nc_ + j] += sign * blk.at(r, (int)s, j);
    double *globalsOfC = cellGlobal + (size_t)ownedOrder_[c] * nc_ * ng_;
    for (int r : rows)
      for (int k = 0; k < ng_; ++k) globalsOfC[r * ng_ + k] += sign * blk.global(r, k);
    return 0;
  };

  PetscCall(PetscLogEventBegin(kFluxAD, 0, 0, 0, 0)); // face and cell AD with the chain rule
  for (size_t fi = 0; fi < mesh_.faces.size(); ++fi) {
    const FaceGeom &f = mesh_.faces[fi];
    const PetscInt L = f.left, R = f.right;
    const bool ownL = ownedIndex_[L] >= 0, ownR = R >= 0 && ownedIndex_[R] >= 0;
    if (!ownL && !ownR) continue;
    const BlockPlan &plan = faceBlock_[fi];
    if (R >= 0) {
      setValues(UL, cellState(U, L));
      setValues(UR, cellState(U, R));
      setValues(QL, &Q_[(size_t)L * qd]);
      setValues(QR, &Q_[(size_t)R * qd]);
      phys_.interiorFlux(f, mesh_.cells[L], mesh_.cells[R], UL.data(), UR.data(), QL.data(), QR.data(),
                         GI.data(), ctx, Fad.data());
      resetBlock(plan);
      const int pL = blk.position(L), pR = blk.position(R);
      for (int r : rows)
        for (int i = 0; i < nsc; ++i) {
          blk.at(r, pL, comps[i]) += Fad[r].dx(i);
          blk.at(r, pR, comps[i]) += Fad[r].dx(nsc + i);
        }
      if (compact) {
        const double dL = Fad[cc].dx(cs), dR = Fad[cc].dx(nsc + cs);
        compact_.add(L, L, dL);
        compact_.add(L, R, dR);
        compact_.add(R, L, -dL);
        compact_.add(R, R, -dR);
      }
      addGlobalColumns(gI);
      chainGradients(L, 2 * nsc, seeds.flux);
      chainGradients(R, 2 * nsc + nq, seeds.flux);
    } else {
      setValues(UB, cellState(U, L));
      setValues(QB, &Q_[(size_t)L * qd]);
      phys_.boundaryFlux(f, mesh_.cells[L], UB.data(), QB.data(), GB.data(), ctx, Fad.data());
      resetBlock(plan);
      for (int r : rows)
        for (int i = 0; i < nsc; ++i) blk.at(r, 0, comps[i]) += Fad[r].dx(i);
      if (compact) compact_.add(L, L, Fad[cc].dx(cs));
      addGlobalColumns(gB);
      chainGradients(L, nsc, seeds.flux);
      if (ng_ > 0 && ownL) {
        // This face's part of the global rows, seeded as its flux: its cell's unknowns, the gradients the
        // flux reads (chained to the cell's neighbours and the globals), the globals.
        for (auto &r : RG) r = 0.0;
        phys_.boundaryGlobalResidual(f, mesh_.cells[L], UB.data(), QB.data(), GB.data(), ctx, RG.data());
        const size_t o = ownedOrder_[L];
        for (int g = 0; g < ng_; ++g) {
          for (int i = 0; i < nsc; ++i) globalRowAt(o, g, L, comps[i]) += RG[g].dx(i);
          for (int l = 0; l < ng_ && seeds.globals; ++l) globalGlobal[g * ng_ + l] += RG[g].dx(gB + l);
          for (int e = 0; e < nq; ++e) {
            const double a = RG[g].dx(nsc + e);
            if (a == 0.0) continue;
            const size_t m = (size_t)L * qd + seeds.flux[e];
            for (size_t i = dQRow_[m]; i < dQRow_[m + 1]; ++i) {
              const GradientDerivative &d = dQ_[i];
              if (d.slot >= 0)
                globalRowAt(o, g, d.slot ? neighbours_[L][d.slot - 1] : L, d.comp) += a * d.value;
              else if (seeds.globals)
                globalGlobal[g * ng_ + d.comp] += a * d.value;
            }
          }
        }
      }
    }
    PetscCall(insert(L, 1.0, &placeLeft_[plan.start]));
    if (R >= 0) PetscCall(insert(R, -1.0, &placeRight_[plan.start]));
  }

  for (size_t o = 0; o < ownedCells_.size(); ++o) {
    const PetscInt c = ownedCells_[o];
    const double *u = cellState(U, c);
    setValues(UC, u);
    setValues(UdC, &Udot[ownedIndex_[c]]);
    setValues(QC, &Q_[(size_t)c * qd]);
    phys_.cellResidual(mesh_.cells[c], UC.data(), UdC.data(), QC.data(), GC.data(), GdC.data(), ctx,
                       Fad.data());
    resetBlock(cellBlock_[c]);
    for (int r : rows)
      for (int i = 0; i < nsc; ++i) blk.at(r, 0, comps[i]) += Fad[r].dx(i) + shift * Fad[r].dx(nsc + i);
    if (compact) compact_.add(c, c, Fad[cc].dx(cs) + shift * Fad[cc].dx(nsc + cs));
    addGlobalColumns(gC, gC + ng_);
    chainGradients(c, 2 * nsc, seeds.cell);
    PetscCall(insert(c, 1.0, &placeLeft_[cellBlock_[c].start]));
    if (!ng_) continue;
    // this cell's part of the global rows: its own unknowns and the globals
    setValues(UG, u);
    for (auto &r : RG) r = 0.0;
    phys_.cellGlobalResidual(mesh_.cells[c], UG.data(), GG.data(), ctx, RG.data());
    for (int g = 0; g < ng_; ++g) {
      for (int i = 0; i < nsc; ++i) globalRowAt(o, g, c, comps[i]) += RG[g].dx(i);
      for (int l = 0; l < ng_ && seeds.globals; ++l) globalGlobal[g * ng_ + l] += RG[g].dx(nsc + l);
    }
  }
  if (ng_ > 0 && gOwned_ >= 0 && seeds.globals) { // the globals' own part of their rows, once
    std::vector<AD> GA, GdA;
    seedGlobals(2 * ng_, 0, ng_, GA, GdA);
    for (auto &r : RG) r = 0.0;
    phys_.globalResidual(GA.data(), GdA.data(), ctx, RG.data());
    for (int g = 0; g < ng_; ++g)
      for (int l = 0; l < ng_; ++l) globalGlobal[g * ng_ + l] += RG[g].dx(l) + shift * RG[g].dx(ng_ + l);
  }
  PetscCall(PetscLogEventEnd(kFluxAD, 0, 0, 0, 0));
  if (pinCell_ >= 0) {
    // The gauge row replaces the pinned component's equation.
    const int ip = phys_.pinnedComponent();
    const double *u = cellState(U, pinCell_);
    std::vector<AD> UP(nc_);
    for (int k = 0; k < nc_; ++k) UP[k] = AD(nc_, k, u[k]);
    phys_.pinResidual(mesh_.cells[pinCell_], UP.data(), ctx, Fad.data());
    const size_t width = stencil_[pinCell_].size() * nc_, p = stencilPosition(pinCell_, pinCell_);
    double *row = &rows_[rowOffset_[pinCell_] + ip * width];
    std::fill(row, row + width, 0.0);
    const size_t o = std::lower_bound(ownedCells_.begin(), ownedCells_.end(), pinCell_) - ownedCells_.begin();
    std::fill(cellGlobal + (o * nc_ + ip) * ng_, cellGlobal + (o * nc_ + ip + 1) * ng_, 0.0);
    for (int j = 0; j < nc_; ++j) row[p * nc_ + j] = Fad[ip].dx(j);
    if (compact && ip == cc) {
      compact_.clearRow(pinCell_);
      compact_.add(pinCell_, pinCell_, Fad[ip].dx(ip));
    }
  }
  if (decoupleGlobals_) std::fill(cellGlobal, globalGlobal, 0.0);
  return 0;
}

PetscErrorCode Assembler::createCompactBlock(int component, Mat *M) {
  std::vector<PetscInt> cellGlobal(localIndex_.size());
  for (size_t c = 0; c < cellGlobal.size(); ++c) cellGlobal[c] = this->cellGlobal((PetscInt)c);
  PetscCall(compact_.setUp(mesh_.dm, component, ownedCells_, localIndex_, cellGlobal, neighbours_));
  PetscCall(compact_.createMatrix(M));
  compactMatrix_ = *M;
  return 0;
}

namespace {
// What createMatrix made a matrix for, kept with the matrix.
struct MatrixPattern {
  Assembler::Stencil stencil;
  Assembler::Part part;
};
const char *kPatternKey = "holdfast_pattern";
} // namespace

void Assembler::buildBlockPlans() {
  blockCells_.clear();
  placeLeft_.clear();
  placeRight_.clear();
  // cells: the block's, from a (a face's left cell or a cell) and b (a face's right cell, or -1), each
  // once; left, right: the cells whose stencils the places are in (-1 or not owned: none)
  auto plan = [&](PetscInt a, PetscInt b, PetscInt left, PetscInt right) {
    BlockPlan p{blockCells_.size(), 0};
    for (PetscInt c : {a, b}) {
      if (c < 0) continue;
      for (size_t s = 0; s <= neighbours_[c].size(); ++s) {
        const PetscInt x = s ? neighbours_[c][s - 1] : c;
        if (std::find(blockCells_.begin() + p.start, blockCells_.end(), x) == blockCells_.end())
          blockCells_.push_back(x);
      }
    }
    p.count = blockCells_.size() - p.start;
    const bool l = left >= 0 && ownedIndex_[left] >= 0, r = right >= 0 && ownedIndex_[right] >= 0;
    for (size_t k = p.start; k < blockCells_.size(); ++k) {
      placeLeft_.push_back(l ? (uint32_t)stencilPosition(left, blockCells_[k]) : 0);
      placeRight_.push_back(r ? (uint32_t)stencilPosition(right, blockCells_[k]) : 0);
    }
    return p;
  };
  faceBlock_.assign(mesh_.faces.size(), {});
  for (size_t fi = 0; fi < mesh_.faces.size(); ++fi) {
    const FaceGeom &f = mesh_.faces[fi];
    const bool ownL = ownedIndex_[f.left] >= 0, ownR = f.right >= 0 && ownedIndex_[f.right] >= 0;
    if (ownL || ownR) faceBlock_[fi] = plan(f.left, f.right, f.left, f.right);
  }
  cellBlock_.assign(mesh_.numCells, {});
  for (PetscInt c : ownedCells_) cellBlock_[c] = plan(c, -1, c, -1);
}

size_t Assembler::stencilPosition(PetscInt c, PetscInt s) const {
  const std::vector<PetscInt> &st = stencil_[c];
  return std::lower_bound(st.begin(), st.end(), s,
                          [this](PetscInt a, PetscInt b) { return globalOrder(a, b); }) -
         st.begin();
}

void Assembler::buildRing() {
  if (!ringCells_.empty()) return;
  ringCells_.assign(ownedCells_.size(), {});
  ringPosition_.assign(ownedCells_.size(), {});
  for (size_t o = 0; o < ownedCells_.size(); ++o) {
    const PetscInt c = ownedCells_[o];
    const std::vector<PetscInt> &nb = neighbours_[c];
    std::vector<PetscInt> &ring = ringCells_[o];
    ring.assign(1, c);
    ring.insert(ring.end(), nb.begin(), nb.end());
    std::sort(ring.begin(), ring.end(), [this](PetscInt a, PetscInt b) { return globalOrder(a, b); });
    ring.erase(std::unique(ring.begin(), ring.end()), ring.end());
    // A cell of the second ring reaches c's rows through a neighbour's gradient, and its entries are summed
    // into that neighbour's (constant and linear fields keep their image to first order).
    for (PetscInt s : stencil_[c]) {
      PetscInt into = c;
      if (s == c || std::find(nb.begin(), nb.end(), s) != nb.end())
        into = s;
      else
        for (PetscInt m : nb)
          if (std::find(neighbours_[m].begin(), neighbours_[m].end(), s) != neighbours_[m].end()) {
            into = m;
            break;
          }
      ringPosition_[o].push_back((int)(std::find(ring.begin(), ring.end(), into) - ring.begin()));
    }
  }
}

void Assembler::rowOf(size_t o, int r, Stencil stencil, Part part, std::vector<PetscScalar> *values,
                      std::vector<PetscInt> *columns) const {
  const PetscInt c = ownedCells_[o], row = globalDof_[localIndex_[c] + r];
  const std::vector<PetscInt> &st = stencil_[c];
  const bool ring = stencil == Stencil::OneRing;
  const std::vector<PetscInt> &cells = ring ? ringCells_[o] : st;
  const size_t width = st.size() * nc_;
  std::vector<double> &sum = rowSum_;
  sum.assign(cells.size() * nc_, 0.0);
  const double *source = rows_ ? &rows_[rowOffset_[c] + r * width] : nullptr; // none yet: zeros
  for (size_t p = 0; p < st.size() && source; ++p) {
    const size_t q = ring ? ringPosition_[o][p] : p;
    for (int j = 0; j < nc_; ++j) sum[q * nc_ + j] += source[p * nc_ + j];
  }
  values->clear();
  if (columns) columns->clear();
  const double *globals = rows_ ? &rows_[globalCoupling_ + (o * nc_ + r) * ng_] : nullptr;
  bool globalsDue = ng_ > 0 && holds(part, r, -1, false);
  auto addGlobals = [&] {
    for (int k = 0; k < ng_; ++k) {
      values->push_back(globals ? globals[k] : 0.0);
      if (columns) columns->push_back(gIndex_ + k);
    }
    globalsDue = false;
  };
  for (size_t q = 0; q < cells.size(); ++q) {
    const PetscInt base = cellGlobal(cells[q]);
    if (globalsDue && base > gIndex_) addGlobals();
    for (int j = 0; j < nc_; ++j)
      if (holds(part, r, j, base + j == row)) {
        values->push_back(sum[q * nc_ + j]);
        if (columns) columns->push_back(base + j);
      }
  }
  if (globalsDue) addGlobals();
}

PetscErrorCode Assembler::addGlobalRows(Mat M, Part part) {
  if (!ng_) return 0;
  // Each rank adds its cells' parts and its part of the globals' own block.
  std::vector<PetscInt> held;
  std::vector<double> none(rows_ ? 0 : rowBlockSize_ - globalCoupling_, 0.0); // no Jacobian yet: zeros
  const double *globalRow = rows_ ? &rows_[globalCoupling_ + ownedCells_.size() * nc_ * ng_]
                                  : none.data() + ownedCells_.size() * nc_ * ng_,
               *globalGlobal = globalRow + globalStencilOffset_.back();
  for (size_t o = 0; o < ownedCells_.size(); ++o) {
    const std::vector<PetscInt> &st = globalStencil_[o];
    const PetscInt width = (PetscInt)(st.size() * nc_);
    held.resize(width);
    for (PetscInt e = 0; e < width; ++e)
      held[e] = holds(part, -1, (int)(e % nc_), false) ? globalDof_[localIndex_[st[e / nc_]] + e % nc_] : -1;
    for (int g = 0; g < ng_; ++g) {
      const PetscInt grow = gIndex_ + g;
      PetscCall(MatSetValues(M, 1, &grow, width, held.data(),
                             globalRow + globalStencilOffset_[o] + (size_t)g * width, ADD_VALUES));
    }
  }
  for (int g = 0; g < ng_; ++g)
    for (int l = 0; l < ng_; ++l) {
      const PetscInt grow = gIndex_ + g, gcol = gIndex_ + l;
      if (holds(part, -1, -1, g == l))
        PetscCall(MatSetValues(M, 1, &grow, 1, &gcol, &globalGlobal[g * ng_ + l], ADD_VALUES));
    }
  return 0;
}

PetscErrorCode Assembler::assemble(Mat M) {
  PetscContainer box = nullptr;
  MatrixPattern *pattern;
  PetscCall(PetscObjectQuery((PetscObject)M, kPatternKey, (PetscObject *)&box));
  PetscCheck(box, PetscObjectComm((PetscObject)M), PETSC_ERR_ARG_WRONG,
             "The Jacobian's matrices are made by Assembler::createMatrix");
  PetscCall(PetscContainerGetPointer(box, (void **)&pattern));
  // A cell's row in the row blocks is the matrix's row where the matrix holds every entry of the exact
  // stencil.
  const bool whole = pattern->stencil == Stencil::Exact && pattern->part == Part::All && ng_ == 0;
  PetscBool seq;
  PetscCall(PetscObjectTypeCompare((PetscObject)M, MATSEQAIJ, &seq));
  if (seq && pattern->stencil == Stencil::OneRing && pattern->part == Part::All && ng_ == 0 && rows_)
    return sumRingInPlace(M);
  if (ng_) PetscCall(MatZeroEntries(M)); // the global rows are sums over the ranks
  std::vector<PetscScalar> values;
  for (size_t o = 0; o < ownedCells_.size(); ++o) {
    const PetscInt c = ownedCells_[o];
    for (int r = 0; r < nc_; ++r) {
      const PetscInt row = globalDof_[localIndex_[c] + r];
      const double *v = &rows_[rowOffset_[c] + r * stencil_[c].size() * nc_];
      if (!whole) {
        rowOf(o, r, pattern->stencil, pattern->part, &values, nullptr);
        v = values.data();
      }
      if (whole || !values.empty()) PetscCall(MatSetValuesRow(M, row, v));
    }
  }
  if (ng_) { // the rows written whole count as inserted: the sums come after a flush
    PetscCall(MatAssemblyBegin(M, MAT_FLUSH_ASSEMBLY));
    PetscCall(MatAssemblyEnd(M, MAT_FLUSH_ASSEMBLY));
    PetscCall(addGlobalRows(M, pattern->part));
  }
  PetscCall(MatAssemblyBegin(M, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(M, MAT_FINAL_ASSEMBLY));
  return 0;
}

// A serial one-ring matrix of every component without globals: each row is its cell's ring in the order of
// global numbers, every component of each (as createMatrix checked), so the row blocks are summed straight
// into its values, where rowOf would gather each row first.
PetscErrorCode Assembler::sumRingInPlace(Mat M) {
  PetscInt n;
  const PetscInt *ia, *ja;
  PetscBool done;
  PetscScalar *a;
  PetscCall(MatGetRowIJ(M, 0, PETSC_FALSE, PETSC_FALSE, &n, &ia, &ja, &done));
  PetscCheck(done, PETSC_COMM_SELF, PETSC_ERR_PLIB, "The one-ring matrix gives no row structure");
  PetscCall(MatSeqAIJGetArray(M, &a));
  for (size_t o = 0; o < ownedCells_.size(); ++o) {
    const PetscInt c = ownedCells_[o];
    const size_t width = stencil_[c].size() * nc_, ringWidth = ringCells_[o].size() * nc_;
    const std::vector<int> &into = ringPosition_[o];
    for (int r = 0; r < nc_; ++r) {
      double *row = a + ia[globalDof_[localIndex_[c] + r]];
      const double *source = &rows_[rowOffset_[c] + r * width];
      std::fill(row, row + ringWidth, 0.0);
      for (size_t p = 0; p < into.size(); ++p)
        for (int j = 0; j < nc_; ++j) row[into[p] * nc_ + j] += source[p * nc_ + j];
    }
  }
  PetscCall(MatSeqAIJRestoreArray(M, &a));
  PetscCall(MatRestoreRowIJ(M, 0, PETSC_FALSE, PETSC_FALSE, &n, &ia, &ja, &done));
  return 0;
}

PetscErrorCode Assembler::holdsRowBlocks(Mat M, bool *yes) const {
  *yes = false;
  PetscContainer box = nullptr;
  PetscCall(PetscObjectQuery((PetscObject)M, kPatternKey, (PetscObject *)&box));
  if (!box || ng_) return 0;
  MatrixPattern *pattern;
  PetscCall(PetscContainerGetPointer(box, (void **)&pattern));
  PetscBool seq;
  PetscCall(PetscObjectTypeCompare((PetscObject)M, MATSEQAIJ, &seq));
  *yes = seq && pattern->stencil == Stencil::Exact && pattern->part == Part::All;
  return 0;
}

// The pattern is that of the row blocks (owned cell, its equation, the stencil's cells, their unknowns): a
// preallocator takes it from the rows each Jacobian is written as, so that the matrix holds no more than
// its values, and each Jacobian writes its rows whole (MatSetValuesRow). A one-ring matrix has the same
// values with the columns outside the ring moved into the ring, where they add up.
PetscErrorCode Assembler::createMatrix(Mat *J, Stencil stencil, Part part) {
  DM dm = mesh_.dm;
  MPI_Comm comm = PetscObjectComm((PetscObject)dm);
  PetscCall(DMSetMatrixPreallocateSkip(dm, PETSC_TRUE));
  PetscCall(DMCreateMatrix(dm, J));
  PetscCall(DMSetMatrixPreallocateSkip(dm, PETSC_FALSE));
  PetscBool aij;
  PetscCall(PetscObjectTypeCompareAny((PetscObject)*J, &aij, MATSEQAIJ, MATMPIAIJ, ""));
  MatType type;
  PetscCall(MatGetType(*J, &type));
  PetscCheck(aij, comm, PETSC_ERR_SUP, "The Jacobian is assembled as AIJ (-dm_mat_type aij), not %s", type);
  ISLocalToGlobalMapping l2g;
  PetscCall(DMGetLocalToGlobalMapping(dm, &l2g));
  PetscCall(MatSetLocalToGlobalMapping(*J, l2g, l2g));
  if (stencil == Stencil::OneRing) buildRing();
  Mat pre;
  PetscInt m, n;
  PetscCall(MatGetLocalSize(*J, &m, &n));
  PetscCall(MatCreate(comm, &pre));
  PetscCall(MatSetType(pre, MATPREALLOCATOR));
  PetscCall(MatSetSizes(pre, m, n, PETSC_DETERMINE, PETSC_DETERMINE));
  PetscCall(MatSetUp(pre));
  std::vector<PetscScalar> values;
  std::vector<PetscInt> columns;
  for (size_t o = 0; o < ownedCells_.size(); ++o)
    for (int r = 0; r < nc_; ++r) {
      const PetscInt row = globalDof_[localIndex_[ownedCells_[o]] + r];
      rowOf(o, r, stencil, part, &values, &columns);
      PetscCall(
          MatSetValues(pre, 1, &row, (PetscInt)columns.size(), columns.data(), values.data(), ADD_VALUES));
    }
  PetscCall(addGlobalRows(pre, part));
  PetscCall(MatAssemblyBegin(pre, MAT_FINAL_ASSEMBLY));
  PetscCall(MatAssemblyEnd(pre, MAT_FINAL_ASSEMBLY));
  // Assembled with explicit zeros, so that the pattern is there before the first Jacobian (coloring).
  PetscCall(MatPreallocatorPreallocate(pre, PETSC_TRUE, *J));
  PetscCall(MatDestroy(&pre));
  // MatSetValuesRow trusts the values to be the matrix's row in its order: each cell row is checked once.
  for (size_t o = 0; o < ownedCells_.size(); ++o)
    for (int r = 0; r < nc_; ++r) {
      const PetscInt row = globalDof_[localIndex_[ownedCells_[o]] + r];
      PetscInt ncols;
      const PetscInt *cols;
      rowOf(o, r, stencil, part, &values, &columns);
      PetscCall(MatGetRow(*J, row, &ncols, &cols, NULL));
      const bool same = (size_t)ncols == columns.size() && std::equal(columns.begin(), columns.end(), cols);
      PetscCall(MatRestoreRow(*J, row, &ncols, &cols, NULL));
      PetscCheck(same, PETSC_COMM_SELF, PETSC_ERR_PLIB,
                 "Jacobian row %" PetscInt_FMT " is not the row the assembler writes", row);
    }
  // Only the global rows, on the first rank, take other ranks' entries.
  if (!ng_) PetscCall(MatSetOption(*J, MAT_NO_OFF_PROC_ENTRIES, PETSC_TRUE));
  MatrixPattern *pattern;
  PetscContainer box;
  PetscCall(PetscNew(&pattern));
  *pattern = {stencil, part};
  PetscCall(PetscContainerCreate(comm, &box));
  PetscCall(PetscContainerSetPointer(box, pattern));
  PetscCall(PetscContainerSetUserDestroy(box, PetscContainerUserDestroyDefault));
  PetscCall(PetscObjectCompose((PetscObject)*J, kPatternKey, (PetscObject)box));
  PetscCall(PetscContainerDestroy(&box));
  return 0;
}

} // namespace holdfast
