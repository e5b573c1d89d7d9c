#include "runtime/control/srb_mpc.h"

#include <Eigen/Dense>
#include <algorithm>
#include <cassert>
#include <chrono>
#include <cmath>
#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>
#include <cstdlib>
#include <ctime>

namespace vrpc::control {
namespace {

using Ipopt::Index;
using Ipopt::Number;

constexpr int kNx = 12;  // state size
constexpr int kNu = 12;  // four 3-D forces
constexpr double kInf = 2e19;
constexpr double kGravity = 9.81;

Eigen::Matrix3d rot_z(double yaw) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  Eigen::Matrix3d r;
  r << c, -s, 0, s, c, 0, 0, 0, 1;
  return r;
}

Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}

/// The QP as an Ipopt TNLP. Variables: x_1..x_N then u_0..u_{N−1}. Constraints: 12·N dynamics
/// rows, then 16·N friction rows (leg-major within a step).
class SrbQp : public Ipopt::TNLP {
 public:
  int n = 0;                                          // steps
  std::vector<double> q;                              // 12 state weights
  double alpha = 0;                                   // force weight
  double mu = 0.6, fmax = 0;                          //
  std::vector<Eigen::Matrix3d> rz_t;                  // Rz(ψ_k)ᵀ per step (Θ̇ = Rzᵀ ω)
  std::vector<Eigen::Matrix<double, 3, 12>> b_omega;  // dt·I_w⁻¹ [r_i]× per step
  double dt = 0.06, inv_mass = 0;                     //
  Eigen::Matrix<double, 12, 1> x0;                    // initial state
  std::vector<Eigen::Matrix<double, 12, 1>> ref;      // x_ref for steps 1..N
  std::vector<Contacts> contacts;                     // per step
  // Starting point and the solution (Ipopt's order).
  std::vector<double> x_init, zl_init, zu_init, lambda_init;
  bool warm = false;
  std::vector<double> x_sol, zl_sol, zu_sol, lambda_sol;
  double cost = 0;

  int nvars() const { return 24 * n; }
  int ncons() const { return 28 * n; }
  int xi(int k, int j) const { return kNx * (k - 1) + j; }  // state of step k ≥ 1
  int ui(int k, int j) const { return kNx * n + kNu * k + j; }

  bool get_nlp_info(Index& nv, Index& m, Index& nnz_jac, Index& nnz_h,
                    IndexStyleEnum& style) override {
    nv = nvars();
    m = ncons();
    // Dynamics per step: 12 (x_{k+1}) + 48 (B) + for k ≥ 1 24 (−A); friction 32 per step.
    nnz_jac = n * (12 + 48 + 32) + (n - 1) * 24;
    nnz_h = nvars();
    style = C_STYLE;
    return true;
  }

  bool get_bounds_info(Index nv, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (int i = 0; i < kNx * n; ++i) xl[i] = -kInf, xu[i] = kInf;
    for (int k = 0; k < n; ++k)
      for (int leg = 0; leg < 4; ++leg) {
        const bool stance = contacts[k][leg];
        for (int a = 0; a < 3; ++a) {
          const int i = ui(k, 3 * leg + a);
          if (!stance) {
            xl[i] = xu[i] = 0;
          } else if (a == 2) {
            xl[i] = 0, xu[i] = fmax;
          } else {
            xl[i] = -kInf, xu[i] = kInf;
          }
        }
      }
    // Dynamics right-hand sides: A_0 x0 for step 0, gravity on vz.
    Eigen::Matrix<double, 12, 1> ax0 = x0;
    ax0.segment<3>(0) += dt * rz_t[0] * x0.segment<3>(6);
    ax0.segment<3>(3) += dt * x0.segment<3>(9);
    for (int k = 0; k < n; ++k)
      for (int j = 0; j < kNx; ++j) {
        double rhs = k == 0 ? ax0[j] : 0;
        if (j == 11) rhs -= dt * kGravity;
        gl[kNx * k + j] = gu[kNx * k + j] = rhs;
      }
    for (int r = 12 * n; r < m; ++r) gl[r] = -kInf, gu[r] = 0;
    (void)nv;
    return true;
  }

  bool get_starting_point(Index nv, bool init_x, Number* x, bool init_z, Number* zl, Number* zu,
                          Index m, bool init_lambda, Number* lambda) override {
    if (init_x) std::copy(x_init.begin(), x_init.end(), x);
    if (init_z) {
      std::copy(zl_init.begin(), zl_init.end(), zl);
      std::copy(zu_init.begin(), zu_init.end(), zu);
    }
    if (init_lambda) std::copy(lambda_init.begin(), lambda_init.end(), lambda);
    (void)nv, (void)m;
    return true;
  }

  bool eval_f(Index, const Number* x, bool, Number& obj) override {
    double f = 0;
    for (int k = 1; k <= n; ++k)
      for (int j = 0; j < kNx; ++j) {
        const double e = x[xi(k, j)] - ref[k - 1][j];
        f += q[j] * e * e;
      }
    for (int i = kNx * n; i < nvars(); ++i) f += alpha * x[i] * x[i];
    obj = f;
    return true;
  }

  bool eval_grad_f(Index, const Number* x, bool, Number* g) override {
    for (int k = 1; k <= n; ++k)
      for (int j = 0; j < kNx; ++j) g[xi(k, j)] = 2 * q[j] * (x[xi(k, j)] - ref[k - 1][j]);
    for (int i = kNx * n; i < nvars(); ++i) g[i] = 2 * alpha * x[i];
    return true;
  }

  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    for (int k = 0; k < n; ++k) {
      Eigen::Map<const Eigen::Matrix<double, 12, 1>> xn(x + xi(k + 1, 0));
      Eigen::Map<const Eigen::Matrix<double, 12, 1>> u(x + ui(k, 0));
      Eigen::Matrix<double, 12, 1> r = xn;
      if (k > 0) {
        Eigen::Map<const Eigen::Matrix<double, 12, 1>> xk(x + xi(k, 0));
        r -= xk;
        r.segment<3>(0) -= dt * rz_t[k] * xk.segment<3>(6);
        r.segment<3>(3) -= dt * xk.segment<3>(9);
      }
      r.segment<3>(6) -= b_omega[k] * u;
      for (int leg = 0; leg < 4; ++leg) r.segment<3>(9) -= dt * inv_mass * u.segment<3>(3 * leg);
      for (int j = 0; j < kNx; ++j) g[kNx * k + j] = r[j];
      for (int leg = 0; leg < 4; ++leg) {
        const double fx = u[3 * leg], fy = u[3 * leg + 1], fz = u[3 * leg + 2];
        double* row = g + 12 * n + 16 * k + 4 * leg;
        row[0] = fx - mu * fz;
        row[1] = -fx - mu * fz;
        row[2] = fy - mu * fz;
        row[3] = -fy - mu * fz;
      }
    }
    return true;
  }

  bool eval_jac_g(Index, const Number*, bool, Index, Index, Index* irow, Index* jcol,
                  Number* v) override {
    int e = 0;
    auto put = [&](int r, int c, double val) {
      if (v) {
        v[e] = val;
      } else {
        irow[e] = r;
        jcol[e] = c;
      }
      ++e;
    };
    for (int k = 0; k < n; ++k) {
      const int r0 = kNx * k;
      for (int j = 0; j < kNx; ++j) put(r0 + j, xi(k + 1, j), 1.0);
      if (k > 0) {
        for (int j = 0; j < kNx; ++j) put(r0 + j, xi(k, j), -1.0);
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) put(r0 + a, xi(k, 6 + b), -dt * rz_t[k](a, b));
        for (int a = 0; a < 3; ++a) put(r0 + 3 + a, xi(k, 9 + a), -dt);
      }
      for (int a = 0; a < 3; ++a)
        for (int c = 0; c < kNu; ++c) put(r0 + 6 + a, ui(k, c), -b_omega[k](a, c));
      for (int leg = 0; leg < 4; ++leg)
        for (int a = 0; a < 3; ++a) put(r0 + 9 + a, ui(k, 3 * leg + a), -dt * inv_mass);
      for (int leg = 0; leg < 4; ++leg) {
        const int r = 12 * n + 16 * k + 4 * leg;
        const int fx = ui(k, 3 * leg), fy = fx + 1, fz = fx + 2;
        put(r, fx, 1), put(r, fz, -mu);
        put(r + 1, fx, -1), put(r + 1, fz, -mu);
        put(r + 2, fy, 1), put(r + 2, fz, -mu);
        put(r + 3, fy, -1), put(r + 3, fz, -mu);
      }
    }
    assert(e == n * (12 + 48 + 32) + (n - 1) * 24);
    return true;
  }

  bool eval_h(Index, const Number*, bool, Number obj_factor, Index, const Number*, bool, Index,
              Index* irow, Index* jcol, Number* v) override {
    for (int i = 0; i < nvars(); ++i) {
      if (v) {
        v[i] = obj_factor * 2 * (i < kNx * n ? q[i % kNx] : alpha);
      } else {
        irow[i] = jcol[i] = i;
      }
    }
    return true;
  }

  void finalize_solution(Ipopt::SolverReturn, Index nv, const Number* x, const Number* zl,
                         const Number* zu, Index m, const Number*, const Number* lambda, Number obj,
                         const Ipopt::IpoptData*, Ipopt::IpoptCalculatedQuantities*) override {
    x_sol.assign(x, x + nv);
    zl_sol.assign(zl, zl + nv);
    zu_sol.assign(zu, zu + nv);
    lambda_sol.assign(lambda, lambda + m);
    cost = obj;
  }
};

}  // namespace

struct SrbMpc::Impl {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<SrbQp> qp;
  bool have_previous = false;
};

SrbMpc::SrbMpc(const MpcParams& params) : params_(params), impl_(std::make_unique<Impl>()) {
  impl_->app = IpoptApplicationFactory();
  auto opts = impl_->app->Options();
  opts->SetStringValue("sb", "yes");
  opts->SetIntegerValue("print_level", 0);
  opts->SetStringValue("linear_solver", "mumps");
  // A small KKT system: MUMPS's default 1000% workspace margin costs a fresh allocation (page
  // faults) per factorization, and one refinement step per solve is not needed (measured:
  // about 25% less CPU per solve together).
  opts->SetIntegerValue("mumps_mem_percent", 10);
  opts->SetIntegerValue("min_refinement_steps", 0);
  if (std::getenv("VRPC_IPOPT_TIMING")) {
    opts->SetStringValue("print_timing_statistics", "yes");
    opts->SetIntegerValue("print_level", 3);
  }
  opts->SetStringValue("hessian_constant", "yes");
  opts->SetStringValue("jac_c_constant", "yes");
  opts->SetStringValue("jac_d_constant", "yes");
  opts->SetStringValue("mehrotra_algorithm", "yes");
  opts->SetNumericValue("tol", 1e-6);
  opts->SetIntegerValue("max_iter", 100);
  opts->SetNumericValue("warm_start_bound_push", 1e-6);
  opts->SetNumericValue("warm_start_mult_bound_push", 1e-6);
  opts->SetNumericValue("warm_start_bound_frac", 1e-6);
  opts->SetNumericValue("warm_start_slack_bound_push", 1e-6);
  opts->SetNumericValue("warm_start_slack_bound_frac", 1e-6);
  const Ipopt::ApplicationReturnStatus st = impl_->app->Initialize();
  assert(st == Ipopt::Solve_Succeeded);
  (void)st;
  impl_->qp = new SrbQp();
}

SrbMpc::~SrbMpc() = default;

void SrbMpc::reset() {
  impl_->have_previous = false;
}

MpcResult SrbMpc::solve(const SrbState& s0, const MpcCommand& cmd,
                        const std::vector<Contacts>& contacts,
                        const std::array<Eigen::Vector3d, 4>& feet) {
  assert(!contacts.empty());
  const auto start = std::chrono::steady_clock::now();
  timespec cpu0{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu0);
  SrbQp& qp = *impl_->qp;
  const int n = params_.horizon;
  const double dt = params_.dt;
  const bool same_size = qp.n == n;
  qp.n = n;
  qp.q.assign(params_.q.begin(), params_.q.end());
  qp.alpha = params_.alpha;
  qp.mu = params_.mu;
  qp.fmax = params_.fmax;
  qp.dt = dt;
  qp.inv_mass = 1.0 / params_.mass;
  qp.x0 << s0.rpy, s0.pos, s0.omega, s0.vel;
  qp.contacts.resize(n);
  for (int k = 0; k < n; ++k) qp.contacts[k] = contacts[std::min<int>(k, contacts.size() - 1)];

  // Reference: yaw and position integrate the command from the current state; roll, pitch 0.
  qp.ref.resize(n);
  qp.rz_t.resize(n);
  qp.b_omega.resize(n);
  const Eigen::Matrix3d inertia_body = params_.inertia.asDiagonal();
  double yaw = s0.rpy.z() + cmd.yaw_error;
  Eigen::Vector3d pos = s0.pos + Eigen::Vector3d(cmd.x_error, cmd.y_error, 0);
  const double z_ref = cmd.ground + cmd.height;
  for (int k = 0; k < n; ++k) {
    // Linearize around the reference yaw of step k (step 0: the current yaw).
    const double yaw_k = s0.rpy.z() + cmd.yaw_rate * dt * k;
    const Eigen::Matrix3d rz = rot_z(yaw_k);
    qp.rz_t[k] = rz.transpose();
    const Eigen::Matrix3d inv_iw = (rz * inertia_body * rz.transpose()).inverse();
    // Centre of mass of step k along the reference, for the lever arms.
    const Eigen::Vector3d com = k == 0 ? s0.pos : Eigen::Vector3d(pos.x(), pos.y(), z_ref);
    for (int leg = 0; leg < 4; ++leg)
      qp.b_omega[k].block<3, 3>(0, 3 * leg) = dt * inv_iw * skew(feet[leg] - com);
    yaw += cmd.yaw_rate * dt;
    const Eigen::Vector3d v_world = rot_z(yaw) * Eigen::Vector3d(cmd.vx, cmd.vy, 0);
    pos += v_world * dt;
    auto& r = qp.ref[k];
    r << cmd.roll, cmd.pitch, yaw, pos.x(), pos.y(), z_ref, 0, 0, cmd.yaw_rate, v_world.x(),
        v_world.y(), 0;
  }

  // Starting point: the previous solution shifted by one step, or the reference with gravity
  // shared by the stance feet.
  const int nv = qp.nvars(), m = qp.ncons();
  const bool warm = params_.warm_start && impl_->have_previous && same_size;
  if (warm) {
    qp.x_init = qp.x_sol;
    qp.zl_init = qp.zl_sol;
    qp.zu_init = qp.zu_sol;
    qp.lambda_init = qp.lambda_sol;
    auto shift = [](std::vector<double>& v, int off, int block, int count) {
      std::copy(v.begin() + off + block, v.begin() + off + block * count, v.begin() + off);
    };
    for (auto* v : {&qp.x_init, &qp.zl_init, &qp.zu_init}) {
      shift(*v, 0, kNx, n);
      shift(*v, kNx * n, kNu, n);
    }
    shift(qp.lambda_init, 0, kNx, n);
    shift(qp.lambda_init, 12 * n, 16, n);
    // Forces of legs fixed at zero start at zero; stance forces need fz > 0 strictly inside.
    for (int k = 0; k < n; ++k)
      for (int leg = 0; leg < 4; ++leg) {
        const int i = qp.ui(k, 3 * leg);
        if (!qp.contacts[k][leg]) {
          for (int a = 0; a < 3; ++a) qp.x_init[i + a] = 0;
        } else if (qp.x_init[i + 2] <= 1e-3) {
          qp.x_init[i + 2] = 1.0;
        }
      }
  } else {
    qp.x_init.assign(nv, 0);
    for (int k = 1; k <= n; ++k)
      for (int j = 0; j < kNx; ++j) qp.x_init[qp.xi(k, j)] = qp.ref[k - 1][j];
    for (int k = 0; k < n; ++k) {
      int stance = 0;
      for (int leg = 0; leg < 4; ++leg) stance += qp.contacts[k][leg];
      for (int leg = 0; leg < 4; ++leg)
        if (qp.contacts[k][leg])
          qp.x_init[qp.ui(k, 3 * leg + 2)] = params_.mass * kGravity / std::max(stance, 1);
    }
    qp.zl_init.assign(nv, 0);
    qp.zu_init.assign(nv, 0);
    qp.lambda_init.assign(m, 0);
  }
  qp.warm = warm;
  impl_->app->Options()->SetStringValue("warm_start_init_point", warm ? "yes" : "no");

  const Ipopt::ApplicationReturnStatus status = impl_->app->OptimizeTNLP(impl_->qp);
  MpcResult res;
  res.ok = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  if (res.ok && static_cast<int>(qp.x_sol.size()) == nv) {
    for (int leg = 0; leg < 4; ++leg)
      res.force[leg] = Eigen::Vector3d(qp.x_sol[qp.ui(0, 3 * leg)], qp.x_sol[qp.ui(0, 3 * leg + 1)],
                                       qp.x_sol[qp.ui(0, 3 * leg + 2)]);
    res.cost = qp.cost;
    impl_->have_previous = true;
  } else {
    res.ok = false;
    for (auto& f : res.force) f.setZero();
    impl_->have_previous = false;
  }
  if (IsValid(impl_->app->Statistics()))
    res.iterations = impl_->app->Statistics()->IterationCount();
  timespec cpu1{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &cpu1);
  res.cpu_ms = 1e3 * (cpu1.tv_sec - cpu0.tv_sec) + 1e-6 * (cpu1.tv_nsec - cpu0.tv_nsec);
  res.solve_ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return res;
}

}  // namespace vrpc::control
