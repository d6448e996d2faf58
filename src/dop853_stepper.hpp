#pragma once
// Internal: Dormand and Prince's explicit Runge-Kutta pair 8(5,3) with its 7th-order dense
// output (DOP853, Hairer, Norsett and Wanner, "Solving Ordinary Differential Equations I",
// 2nd ed., Springer 1993, Sections II.5 (the pair), II.6 (dense output), II.10 (the code)),
// written as an odeint-style dense-output stepper:
//
//   Dop853DenseOutput<State> dense(abs_tol, rel_tol, max_dt);
//   dense.initialize(x0, t0, dt0);
//   auto [t_old, t_new] = dense.do_step(std::ref(system));   // sys(x, dxdt, t)
//   dense.calc_state(t, x);                                    // t in [t_old, t_new]
//
// Everything that decides accuracy and step size follows Hairer's dop853.f (version of
// April 25, 1996, with the corrections of March 4, 2002) line by line: the 12 stages plus
// the FSAL evaluation at the new point, the error estimate that combines the 5th- and
// 3rd-order embedded estimates (err = |h| err5^2 / sqrt(n (err5^2 + 0.01 err3^2)), norms
// with the per-component scale abs + rel max(|x_old|, |x_new|)), the step-size rule
// (safety 0.9, 0.333 <= h_new / h <= 6, Lund stabilisation beta = 0, no growth right after
// a rejection, a rejected step shrunk by at most 1/0.333), and the dense output
// (three extra stages, contd8's polynomial). Differences from dop853.f: no automatic
// initial step (the caller's dt0 is used, as in odeint), no end point, no stiffness test;
// the extra dense-output stages are computed lazily, on the first calc_state strictly inside
// an accepted step, so steps that are never interpolated cost 12 evaluations, like
// dop853.f with IOUT < 2.
//
// Additions for gaitcycle (none changes a step of dop853.f when unused):
//  - set_error_components(k): the error norm over the first k components only (the
//    model's state when sensitivities ride along: the accepted steps are then those of the
//    state alone, whatever else is carried; dop853.f's RMS then divides by k, not n);
//  - set_max_norm(true): the error estimates' max norm over those components instead of
//    dop853.f's root mean square (odeint's norm; stricter by up to sqrt(k));
//  - set_end_time(t_end): steps are shortened to land on t_end exactly, as dop853.f does
//    at XEND (h = t_end - t once t + 1.01 h passes it);
//  - current_derivative() / previous_derivative(): f at the ends of the last accepted step
//    (its stages 13 and 1, evaluated anyway: FSAL), e.g. for a guard's rate;
//  - calc_state(t, out, count): the interpolant of the first count components only.
//
// Failures throw boost::numeric::odeint::odeint_error (a std::runtime_error, what odeint's
// own steppers throw; it names the time and the step number): the step size below
// 16 eps |t| (or not finite), or more than kMaxConsecutiveRejections rejections in a row.
//
// State: std::vector<double>, std::array<double, N>, or any vector with operator[] and
// size() (and resize() if dynamic; sized at initialize). do_step and calc_state allocate
// nothing. The system passed to do_step is kept (by value, in an inline buffer) until the
// next do_step, because the lazy dense-output stages call it: pass std::ref(system) or a
// small trivially copyable functor (a static_assert says so otherwise).
//
// Not thread-safe: calc_state fills the dense-output cache of the current step (logically
// const, physically mutable).

#include <algorithm>
#include <boost/numeric/odeint/util/odeint_error.hpp>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <limits>
#include <new>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>

namespace gaitcycle::detail {

// Coefficients copied verbatim (only "D" exponents rewritten as "e") from the PARAMETER
// statements of Hairer and Wanner's dop853.f, subroutine DP86CO (version of April 25, 1996;
// SciPy's scipy/integrate/_ivp/dop853_coefficients.py carries the same digits, checked for
// a few of them). Checked by tests/test_dop853.cpp (row sums, quadrature conditions, orders
// 8 and 7) and once offline by a 50-digit evaluation of one step, whose local error order
// tends to 8 and the interpolant's to 7 as h -> 0. Names as in
// dop853.f: a<i><j> row i, column j of the Butcher matrix; b<j> the 8th-order weights;
// bhh<1..3> the 3rd-order estimate's weights on stages 1, 9, 12; er<j> the 5th-order error
// weights; c<i> the nodes; d<4..7><j> the dense output's coefficients on stage j (stages 14
// to 16 are the three extra ones, stage 13 is f at the new point).
namespace dop853_coefficients {
  inline constexpr double c2 = 0.526001519587677318785587544488e-1;
  inline constexpr double c3 = 0.789002279381515978178381316732e-1;
  inline constexpr double c4 = 0.118350341907227396726757197510e+0;
  inline constexpr double c5 = 0.281649658092772603273242802490e+0;
  inline constexpr double c6 = 0.333333333333333333333333333333e+0;
  inline constexpr double c7 = 0.25e+0;
  inline constexpr double c8 = 0.307692307692307692307692307692e+0;
  inline constexpr double c9 = 0.651282051282051282051282051282e+0;
  inline constexpr double c10 = 0.6e+0;
  inline constexpr double c11 = 0.857142857142857142857142857142e+0;
  inline constexpr double c14 = 0.1e+0;
  inline constexpr double c15 = 0.2e+0;
  inline constexpr double c16 = 0.777777777777777777777777777778e+0;
  inline constexpr double b1 = 5.42937341165687622380535766363e-2;
  inline constexpr double b6 = 4.45031289275240888144113950566e0;
  inline constexpr double b7 = 1.89151789931450038304281599044e0;
  inline constexpr double b8 = -5.8012039600105847814672114227e0;
  inline constexpr double b9 = 3.1116436695781989440891606237e-1;
  inline constexpr double b10 = -1.52160949662516078556178806805e-1;
  inline constexpr double b11 = 2.01365400804030348374776537501e-1;
  inline constexpr double b12 = 4.47106157277725905176885569043e-2;
  inline constexpr double bhh1 = 0.244094488188976377952755905512e+0;
  inline constexpr double bhh2 = 0.733846688281611857341361741547e+0;
  inline constexpr double bhh3 = 0.220588235294117647058823529412e-1;
  inline constexpr double er1 = 0.1312004499419488073250102996e-1;
  inline constexpr double er6 = -0.1225156446376204440720569753e+1;
  inline constexpr double er7 = -0.4957589496572501915214079952e+0;
  inline constexpr double er8 = 0.1664377182454986536961530415e+1;
  inline constexpr double er9 = -0.3503288487499736816886487290e+0;
  inline constexpr double er10 = 0.3341791187130174790297318841e+0;
  inline constexpr double er11 = 0.8192320648511571246570742613e-1;
  inline constexpr double er12 = -0.2235530786388629525884427845e-1;
  inline constexpr double a21 = 5.26001519587677318785587544488e-2;
  inline constexpr double a31 = 1.97250569845378994544595329183e-2;
  inline constexpr double a32 = 5.91751709536136983633785987549e-2;
  inline constexpr double a41 = 2.95875854768068491816892993775e-2;
  inline constexpr double a43 = 8.87627564304205475450678981324e-2;
  inline constexpr double a51 = 2.41365134159266685502369798665e-1;
  inline constexpr double a53 = -8.84549479328286085344864962717e-1;
  inline constexpr double a54 = 9.24834003261792003115737966543e-1;
  inline constexpr double a61 = 3.7037037037037037037037037037e-2;
  inline constexpr double a64 = 1.70828608729473871279604482173e-1;
  inline constexpr double a65 = 1.25467687566822425016691814123e-1;
  inline constexpr double a71 = 3.7109375e-2;
  inline constexpr double a74 = 1.70252211019544039314978060272e-1;
  inline constexpr double a75 = 6.02165389804559606850219397283e-2;
  inline constexpr double a76 = -1.7578125e-2;
  inline constexpr double a81 = 3.70920001185047927108779319836e-2;
  inline constexpr double a84 = 1.70383925712239993810214054705e-1;
  inline constexpr double a85 = 1.07262030446373284651809199168e-1;
  inline constexpr double a86 = -1.53194377486244017527936158236e-2;
  inline constexpr double a87 = 8.27378916381402288758473766002e-3;
  inline constexpr double a91 = 6.24110958716075717114429577812e-1;
  inline constexpr double a94 = -3.36089262944694129406857109825e0;
  inline constexpr double a95 = -8.68219346841726006818189891453e-1;
  inline constexpr double a96 = 2.75920996994467083049415600797e1;
  inline constexpr double a97 = 2.01540675504778934086186788979e1;
  inline constexpr double a98 = -4.34898841810699588477366255144e1;
  inline constexpr double a101 = 4.77662536438264365890433908527e-1;
  inline constexpr double a104 = -2.48811461997166764192642586468e0;
  inline constexpr double a105 = -5.90290826836842996371446475743e-1;
  inline constexpr double a106 = 2.12300514481811942347288949897e1;
  inline constexpr double a107 = 1.52792336328824235832596922938e1;
  inline constexpr double a108 = -3.32882109689848629194453265587e1;
  inline constexpr double a109 = -2.03312017085086261358222928593e-2;
  inline constexpr double a111 = -9.3714243008598732571704021658e-1;
  inline constexpr double a114 = 5.18637242884406370830023853209e0;
  inline constexpr double a115 = 1.09143734899672957818500254654e0;
  inline constexpr double a116 = -8.14978701074692612513997267357e0;
  inline constexpr double a117 = -1.85200656599969598641566180701e1;
  inline constexpr double a118 = 2.27394870993505042818970056734e1;
  inline constexpr double a119 = 2.49360555267965238987089396762e0;
  inline constexpr double a1110 = -3.0467644718982195003823669022e0;
  inline constexpr double a121 = 2.27331014751653820792359768449e0;
  inline constexpr double a124 = -1.05344954667372501984066689879e1;
  inline constexpr double a125 = -2.00087205822486249909675718444e0;
  inline constexpr double a126 = -1.79589318631187989172765950534e1;
  inline constexpr double a127 = 2.79488845294199600508499808837e1;
  inline constexpr double a128 = -2.85899827713502369474065508674e0;
  inline constexpr double a129 = -8.87285693353062954433549289258e0;
  inline constexpr double a1210 = 1.23605671757943030647266201528e1;
  inline constexpr double a1211 = 6.43392746015763530355970484046e-1;
  inline constexpr double a141 = 5.61675022830479523392909219681e-2;
  inline constexpr double a147 = 2.53500210216624811088794765333e-1;
  inline constexpr double a148 = -2.46239037470802489917441475441e-1;
  inline constexpr double a149 = -1.24191423263816360469010140626e-1;
  inline constexpr double a1410 = 1.5329179827876569731206322685e-1;
  inline constexpr double a1411 = 8.20105229563468988491666602057e-3;
  inline constexpr double a1412 = 7.56789766054569976138603589584e-3;
  inline constexpr double a1413 = -8.298e-3;
  inline constexpr double a151 = 3.18346481635021405060768473261e-2;
  inline constexpr double a156 = 2.83009096723667755288322961402e-2;
  inline constexpr double a157 = 5.35419883074385676223797384372e-2;
  inline constexpr double a158 = -5.49237485713909884646569340306e-2;
  inline constexpr double a1511 = -1.08347328697249322858509316994e-4;
  inline constexpr double a1512 = 3.82571090835658412954920192323e-4;
  inline constexpr double a1513 = -3.40465008687404560802977114492e-4;
  inline constexpr double a1514 = 1.41312443674632500278074618366e-1;
  inline constexpr double a161 = -4.28896301583791923408573538692e-1;
  inline constexpr double a166 = -4.69762141536116384314449447206e0;
  inline constexpr double a167 = 7.68342119606259904184240953878e0;
  inline constexpr double a168 = 4.06898981839711007970213554331e0;
  inline constexpr double a169 = 3.56727187455281109270669543021e-1;
  inline constexpr double a1613 = -1.39902416515901462129418009734e-3;
  inline constexpr double a1614 = 2.9475147891527723389556272149e0;
  inline constexpr double a1615 = -9.15095847217987001081870187138e0;
  inline constexpr double d41 = -0.84289382761090128651353491142e+1;
  inline constexpr double d46 = 0.56671495351937776962531783590e+0;
  inline constexpr double d47 = -0.30689499459498916912797304727e+1;
  inline constexpr double d48 = 0.23846676565120698287728149680e+1;
  inline constexpr double d49 = 0.21170345824450282767155149946e+1;
  inline constexpr double d410 = -0.87139158377797299206789907490e+0;
  inline constexpr double d411 = 0.22404374302607882758541771650e+1;
  inline constexpr double d412 = 0.63157877876946881815570249290e+0;
  inline constexpr double d413 = -0.88990336451333310820698117400e-1;
  inline constexpr double d414 = 0.18148505520854727256656404962e+2;
  inline constexpr double d415 = -0.91946323924783554000451984436e+1;
  inline constexpr double d416 = -0.44360363875948939664310572000e+1;
  inline constexpr double d51 = 0.10427508642579134603413151009e+2;
  inline constexpr double d56 = 0.24228349177525818288430175319e+3;
  inline constexpr double d57 = 0.16520045171727028198505394887e+3;
  inline constexpr double d58 = -0.37454675472269020279518312152e+3;
  inline constexpr double d59 = -0.22113666853125306036270938578e+2;
  inline constexpr double d510 = 0.77334326684722638389603898808e+1;
  inline constexpr double d511 = -0.30674084731089398182061213626e+2;
  inline constexpr double d512 = -0.93321305264302278729567221706e+1;
  inline constexpr double d513 = 0.15697238121770843886131091075e+2;
  inline constexpr double d514 = -0.31139403219565177677282850411e+2;
  inline constexpr double d515 = -0.93529243588444783865713862664e+1;
  inline constexpr double d516 = 0.35816841486394083752465898540e+2;
  inline constexpr double d61 = 0.19985053242002433820987653617e+2;
  inline constexpr double d66 = -0.38703730874935176555105901742e+3;
  inline constexpr double d67 = -0.18917813819516756882830838328e+3;
  inline constexpr double d68 = 0.52780815920542364900561016686e+3;
  inline constexpr double d69 = -0.11573902539959630126141871134e+2;
  inline constexpr double d610 = 0.68812326946963000169666922661e+1;
  inline constexpr double d611 = -0.10006050966910838403183860980e+1;
  inline constexpr double d612 = 0.77771377980534432092869265740e+0;
  inline constexpr double d613 = -0.27782057523535084065932004339e+1;
  inline constexpr double d614 = -0.60196695231264120758267380846e+2;
  inline constexpr double d615 = 0.84320405506677161018159903784e+2;
  inline constexpr double d616 = 0.11992291136182789328035130030e+2;
  inline constexpr double d71 = -0.25693933462703749003312586129e+2;
  inline constexpr double d76 = -0.15418974869023643374053993627e+3;
  inline constexpr double d77 = -0.23152937917604549567536039109e+3;
  inline constexpr double d78 = 0.35763911791061412378285349910e+3;
  inline constexpr double d79 = 0.93405324183624310003907691704e+2;
  inline constexpr double d710 = -0.37458323136451633156875139351e+2;
  inline constexpr double d711 = 0.10409964950896230045147246184e+3;
  inline constexpr double d712 = 0.29840293426660503123344363579e+2;
  inline constexpr double d713 = -0.43533456590011143754432175058e+2;
  inline constexpr double d714 = 0.96324553959188282948394950600e+2;
  inline constexpr double d715 = -0.39177261675615439165231486172e+2;
  inline constexpr double d716 = -0.14972683625798562581422125276e+3;
}  // namespace dop853_coefficients

namespace dop853_internal {

template <class S, class = void>
struct is_resizable : std::false_type {};
template <class S>
struct is_resizable<S, std::void_t<decltype(std::declval<S&>().resize(std::size_t{}))>>
    : std::true_type {};

template <class S>
void resize_like(S& s, std::size_t n) {
  if constexpr (is_resizable<S>::value) s.resize(n);
}

}  // namespace dop853_internal

template <class State>
class Dop853DenseOutput {
 public:
  /// Consecutive rejections after which do_step gives up (each shrinks h by up to 3x).
  static constexpr int kMaxConsecutiveRejections = 60;
  /// Bytes kept for the system passed to do_step (std::ref needs 8).
  static constexpr std::size_t kSystemStorage = 64;

  /// Step-size control as dop853.f with its default parameters.
  static constexpr double kSafety = 0.9;  // WORK(2)
  static constexpr double kFac1 = 0.333;  // WORK(3): h_new / h >= fac1
  static constexpr double kFac2 = 6.0;    // WORK(4): h_new / h <= fac2
  static constexpr double kBeta = 0.0;    // WORK(5): Lund stabilisation off

  /// max_dt <= 0: no bound on the step.
  Dop853DenseOutput(double abs_tol, double rel_tol, double max_dt = 0.0)
      : abs_tol_(abs_tol), rel_tol_(rel_tol), max_dt_(max_dt) {
    if (!(abs_tol >= 0.0) || !(rel_tol >= 0.0) || abs_tol + rel_tol <= 0.0)
      throw std::invalid_argument("Dop853DenseOutput: tolerances must be >= 0, not both 0");
  }

  /// Error control on components [0, count) only (0: all, the default). Call before
  /// initialize or between steps.
  void set_error_components(std::size_t count) { error_components_ = count; }

  /// The max norm of the scaled error estimates instead of their root mean square (the
  /// default, dop853.f's): err5 and err3 of dop853.f's estimate become max |e_i / sk_i|.
  void set_max_norm(bool max_norm) { max_norm_ = max_norm; }

  /// Steps end on t_end exactly when they would pass it (+-infinity: no end, the default).
  void set_end_time(double t_end) { t_end_ = t_end; }

  /// Starts at (t0, x0); the first trial step is dt0 (its sign is the direction), bounded
  /// by max_dt. Sizes every buffer: nothing is allocated afterwards.
  void initialize(const State& x0, double t0, double dt0) {
    if (!(std::abs(dt0) > 0.0) || !std::isfinite(dt0))
      throw std::invalid_argument("Dop853DenseOutput: dt0 must be finite and nonzero");
    n_ = static_cast<std::size_t>(x0.size());
    for (State* s : {&x_, &x_old_, &x_trial_, &y_stage_}) dop853_internal::resize_like(*s, n_);
    for (State& k : k_) dop853_internal::resize_like(k, n_);
    for (State& r : cont_) dop853_internal::resize_like(r, n_);
    for (std::size_t i = 0; i < n_; ++i) x_[i] = x0[i];
    x_old_ = x_;
    t_ = t_old_ = t0;
    h_ = dt0;
    if (max_dt_ > 0.0 && std::abs(h_) > max_dt_) h_ = std::copysign(max_dt_, dt0);
    step_h_ = 0.0;
    have_k1_ = false;
    k1_in_k13_ = false;
    stages_valid_ = false;
    dense_ready_ = false;
    reject_ = false;
    fac_old_ = 1e-4;
    accepted_steps_ = rejected_steps_ = 0;
    call_ = nullptr;
  }

  /// One accepted step (retrying rejected ones) from current_time(); returns
  /// {previous_time(), current_time()}.
  template <class System>
  std::pair<double, double> do_step(System system) {
    using namespace dop853_coefficients;
    keep_system(system);
    const std::size_t n = n_;
    if (!have_k1_) {
      system(x_, k_[0], t_);
      have_k1_ = true;
    } else if (k1_in_k13_) {
      // FSAL: the last step's stage 13 is f(t, x) here.
      std::swap(k_[0], k_[12]);
      k1_in_k13_ = false;
    }
    // The stages of the last accepted step are overwritten from here on: its interpolant
    // stays available only if it was already formed.
    stages_valid_ = false;
    const State& x = x_;
    State& y = y_stage_;
    State& k1 = k_[0];
    State& k2 = k_[1];
    State& k3 = k_[2];
    State& k4 = k_[3];
    State& k5 = k_[4];
    State& k6 = k_[5];
    State& k7 = k_[6];
    State& k8 = k_[7];
    State& k9 = k_[8];
    State& k10 = k_[9];
    State& k11 = k_[10];
    State& k12 = k_[11];
    State& k13 = k_[12];
    State& xn = x_trial_;
    const std::size_t ne =
        error_components_ == 0 ? n : std::min(error_components_, n);
    int rejections = 0;
    while (true) {
      const double t = t_;
      // dop853.f at XEND: a step that would pass the end (or stop just short of it) ends on it.
      const bool last = std::isfinite(t_end_) && (t + 1.01 * h_ - t_end_) * h_ > 0.0;
      if (last) h_ = t_end_ - t;
      const double h = h_;
      if (!std::isfinite(h) || std::abs(h) < 16.0 * std::numeric_limits<double>::epsilon() *
                                                    std::abs(t))
        fail("step size underflow (h = " + format(h) + ")");

      for (std::size_t i = 0; i < n; ++i) y[i] = x[i] + h * a21 * k1[i];
      system(y, k2, t + c2 * h);
      for (std::size_t i = 0; i < n; ++i) y[i] = x[i] + h * (a31 * k1[i] + a32 * k2[i]);
      system(y, k3, t + c3 * h);
      for (std::size_t i = 0; i < n; ++i) y[i] = x[i] + h * (a41 * k1[i] + a43 * k3[i]);
      system(y, k4, t + c4 * h);
      for (std::size_t i = 0; i < n; ++i)
        y[i] = x[i] + h * (a51 * k1[i] + a53 * k3[i] + a54 * k4[i]);
      system(y, k5, t + c5 * h);
      for (std::size_t i = 0; i < n; ++i)
        y[i] = x[i] + h * (a61 * k1[i] + a64 * k4[i] + a65 * k5[i]);
      system(y, k6, t + c6 * h);
      for (std::size_t i = 0; i < n; ++i)
        y[i] = x[i] + h * (a71 * k1[i] + a74 * k4[i] + a75 * k5[i] + a76 * k6[i]);
      system(y, k7, t + c7 * h);
      for (std::size_t i = 0; i < n; ++i)
        y[i] = x[i] + h * (a81 * k1[i] + a84 * k4[i] + a85 * k5[i] + a86 * k6[i] + a87 * k7[i]);
      system(y, k8, t + c8 * h);
      for (std::size_t i = 0; i < n; ++i)
        y[i] = x[i] + h * (a91 * k1[i] + a94 * k4[i] + a95 * k5[i] + a96 * k6[i] +
                           a97 * k7[i] + a98 * k8[i]);
      system(y, k9, t + c9 * h);
      for (std::size_t i = 0; i < n; ++i)
        y[i] = x[i] + h * (a101 * k1[i] + a104 * k4[i] + a105 * k5[i] + a106 * k6[i] +
                           a107 * k7[i] + a108 * k8[i] + a109 * k9[i]);
      system(y, k10, t + c10 * h);
      for (std::size_t i = 0; i < n; ++i)
        y[i] = x[i] + h * (a111 * k1[i] + a114 * k4[i] + a115 * k5[i] + a116 * k6[i] +
                           a117 * k7[i] + a118 * k8[i] + a119 * k9[i] + a1110 * k10[i]);
      system(y, k11, t + c11 * h);
      const double t_new = last ? t_end_ : t + h;
      for (std::size_t i = 0; i < n; ++i)
        y[i] = x[i] + h * (a121 * k1[i] + a124 * k4[i] + a125 * k5[i] + a126 * k6[i] +
                           a127 * k7[i] + a128 * k8[i] + a129 * k9[i] + a1210 * k10[i] +
                           a1211 * k11[i]);
      system(y, k12, t_new);

      // 8th-order solution and the two error estimates (dop853.f, loop 41).
      double err5 = 0.0, err3 = 0.0;
      for (std::size_t i = 0; i < ne; ++i) {
        const double slope = b1 * k1[i] + b6 * k6[i] + b7 * k7[i] + b8 * k8[i] + b9 * k9[i] +
                             b10 * k10[i] + b11 * k11[i] + b12 * k12[i];
        xn[i] = x[i] + h * slope;
        const double sk = abs_tol_ + rel_tol_ * std::max(std::abs(x[i]), std::abs(xn[i]));
        const double e3 = slope - bhh1 * k1[i] - bhh2 * k9[i] - bhh3 * k12[i];
        const double e5 = er1 * k1[i] + er6 * k6[i] + er7 * k7[i] + er8 * k8[i] + er9 * k9[i] +
                          er10 * k10[i] + er11 * k11[i] + er12 * k12[i];
        if (max_norm_) {
          err3 = std::max(err3, (e3 / sk) * (e3 / sk));
          err5 = std::max(err5, (e5 / sk) * (e5 / sk));
        } else {
          err3 += (e3 / sk) * (e3 / sk);
          err5 += (e5 / sk) * (e5 / sk);
        }
      }
      for (std::size_t i = ne; i < n; ++i)  // carried along, not error-controlled
        xn[i] = x[i] + h * (b1 * k1[i] + b6 * k6[i] + b7 * k7[i] + b8 * k8[i] + b9 * k9[i] +
                            b10 * k10[i] + b11 * k11[i] + b12 * k12[i]);
      double deno = err5 + 0.01 * err3;
      if (deno <= 0.0) deno = 1.0;
      // (With the max norm the squares' maxima play the sums' part, over one component.)
      const double count = max_norm_ ? 1.0 : static_cast<double>(ne);
      const double err = std::abs(h) * err5 * std::sqrt(1.0 / (count * deno));

      if (err <= 1.0) {  // accepted (a NaN error never is)
        const double fac11 = std::pow(err, kExpo1);
        double fac = fac11 / std::pow(fac_old_, kBeta);
        fac = std::max(1.0 / kFac2, std::min(1.0 / kFac1, fac / kSafety));
        double h_new = h / fac;
        fac_old_ = std::max(err, 1e-4);
        system(xn, k13, t_new);  // FSAL: stage 1 of the next step
        if (max_dt_ > 0.0 && std::abs(h_new) > max_dt_) h_new = std::copysign(max_dt_, h);
        if (reject_) h_new = std::copysign(std::min(std::abs(h_new), std::abs(h)), h);
        reject_ = false;
        std::swap(x_old_, x_);
        std::swap(x_, x_trial_);
        t_old_ = t;
        t_ = t_new;
        step_h_ = h;
        h_ = h_new;
        k1_in_k13_ = true;
        stages_valid_ = true;
        dense_ready_ = false;
        ++accepted_steps_;
        return {t_old_, t_};
      }
      // Rejected: shrink by err^(1/8) / safety, at most by 1 / fac1. A non-finite error
      // (overflow, NaN from the system) shrinks by the most allowed.
      const double shrink = std::isfinite(err) ? std::min(1.0 / kFac1, std::pow(err, kExpo1) / kSafety)
                                               : 1.0 / kFac1;
      h_ = h / shrink;
      reject_ = true;
      ++rejected_steps_;
      if (++rejections > kMaxConsecutiveRejections)
        fail(std::to_string(rejections) + " consecutive rejected steps (h = " +
             format(h_) + ")");
    }
  }

  /// The 7th-order interpolant of the last accepted step at t, for t in
  /// [previous_time(), current_time()] (outside, the polynomial is extrapolated); at both
  /// ends it returns the stored states exactly. The first evaluation strictly inside a step
  /// costs the 3 extra stages. Throws std::logic_error for an interior t before the first
  /// step, or after a do_step that threw before the interpolant of the step before it had
  /// been formed (its stages are gone).
  template <class StateOut>
  void calc_state(double t, StateOut& out) const {
    calc_state(t, out, n_);
  }

  /// calc_state for the components [0, count) only (count <= the state's size), e.g. the
  /// model's state without the sensitivities carried with it.
  template <class StateOut>
  void calc_state(double t, StateOut& out, std::size_t count) const {
    const std::size_t n = std::min(count, n_);
    if (t == t_) {
      for (std::size_t i = 0; i < n; ++i) out[i] = x_[i];
      return;
    }
    if (t == t_old_) {
      for (std::size_t i = 0; i < n; ++i) out[i] = x_old_[i];
      return;
    }
    if (!dense_ready_) {
      if (!stages_valid_)
        throw std::logic_error("Dop853DenseOutput::calc_state: no accepted step to interpolate");
      prepare_dense();
    }
    const double s = (t - t_old_) / step_h_;
    const double s1 = 1.0 - s;
    for (std::size_t i = 0; i < n; ++i) {
      const double conpar = cont_[3][i] + s * (cont_[4][i] + s1 * (cont_[5][i] + s * cont_[6][i]));
      out[i] = x_old_[i] +
               s * (cont_[0][i] + s1 * (cont_[1][i] + s * (cont_[2][i] + s1 * conpar)));
    }
  }

  /// f(current_time(), current_state()): stage 13 of the last accepted step (FSAL), valid
  /// from its acceptance to the next do_step.
  const State& current_derivative() const {
    if (!k1_in_k13_) throw std::logic_error("Dop853DenseOutput: no accepted step yet");
    return k_[12];
  }
  /// f(previous_time(), previous_state()): stage 1 of the last accepted step, valid as
  /// current_derivative().
  const State& previous_derivative() const {
    if (!k1_in_k13_) throw std::logic_error("Dop853DenseOutput: no accepted step yet");
    return k_[0];
  }

  /// The state at current_time().
  const State& current_state() const { return x_; }
  double current_time() const { return t_; }
  const State& previous_state() const { return x_old_; }
  double previous_time() const { return t_old_; }
  /// The step size the next do_step will try first.
  double current_time_step() const { return h_; }

  long accepted_steps() const { return accepted_steps_; }
  long rejected_steps() const { return rejected_steps_; }

 private:
  static constexpr double kExpo1 = 1.0 / 8.0 - kBeta * 0.2;

  template <class System>
  void keep_system(System& system) {
    using Stored = std::decay_t<System>;
    static_assert(sizeof(Stored) <= kSystemStorage &&
                      alignof(Stored) <= alignof(std::max_align_t),
                  "Dop853DenseOutput keeps the system for dense output: pass std::ref(system)");
    static_assert(std::is_trivially_copyable_v<Stored> &&
                      std::is_trivially_destructible_v<Stored>,
                  "Dop853DenseOutput keeps the system for dense output: pass std::ref(system)");
    ::new (static_cast<void*>(system_storage_)) Stored(system);
    call_ = [](void* p, const State& x, State& dxdt, double t) {
      (*std::launder(static_cast<Stored*>(p)))(x, dxdt, t);
    };
  }

  static std::string format(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.17g", v);
    return buf;
  }

  [[noreturn]] void fail(const std::string& what) const {
    throw boost::numeric::odeint::odeint_error("DOP853 failed at t = " + format(t_) + ", step " +
                                               std::to_string(accepted_steps_ + 1) + ": " + what);
  }

  // dop853.f, loops 62, 51-53 and 63, for the last accepted step [t_old_, t_] of size
  // step_h_. cont_[0..6] are its CONT(.+NRD*1..7); CONT(.) itself is x_old_. The stages
  // 1..13 of that step are still in k_ (the next do_step overwrites them).
  void prepare_dense() const {
    using namespace dop853_coefficients;
    const std::size_t n = n_;
    const double h = step_h_;
    const double t = t_old_;
    const State& x = x_old_;
    const State& k1 = k_[0];
    const State& k6 = k_[5];
    const State& k7 = k_[6];
    const State& k8 = k_[7];
    const State& k9 = k_[8];
    const State& k10 = k_[9];
    const State& k11 = k_[10];
    const State& k12 = k_[11];
    const State& k13 = k_[12];
    State& k14 = k_[13];
    State& k15 = k_[14];
    State& k16 = k_[15];
    State& y = y_stage_;
    for (std::size_t i = 0; i < n; ++i) {
      const double ydiff = x_[i] - x[i];
      const double bspl = h * k1[i] - ydiff;
      cont_[0][i] = ydiff;
      cont_[1][i] = bspl;
      cont_[2][i] = ydiff - h * k13[i] - bspl;
    }
    for (std::size_t i = 0; i < n; ++i)
      y[i] = x[i] + h * (a141 * k1[i] + a147 * k7[i] + a148 * k8[i] + a149 * k9[i] +
                         a1410 * k10[i] + a1411 * k11[i] + a1412 * k12[i] + a1413 * k13[i]);
    call_(system_storage_, y, k14, t + c14 * h);
    for (std::size_t i = 0; i < n; ++i)
      y[i] = x[i] + h * (a151 * k1[i] + a156 * k6[i] + a157 * k7[i] + a158 * k8[i] +
                         a1511 * k11[i] + a1512 * k12[i] + a1513 * k13[i] + a1514 * k14[i]);
    call_(system_storage_, y, k15, t + c15 * h);
    for (std::size_t i = 0; i < n; ++i)
      y[i] = x[i] + h * (a161 * k1[i] + a166 * k6[i] + a167 * k7[i] + a168 * k8[i] +
                         a169 * k9[i] + a1613 * k13[i] + a1614 * k14[i] + a1615 * k15[i]);
    call_(system_storage_, y, k16, t + c16 * h);
    for (std::size_t i = 0; i < n; ++i) {
      cont_[3][i] = h * (d41 * k1[i] + d46 * k6[i] + d47 * k7[i] + d48 * k8[i] + d49 * k9[i] +
                         d410 * k10[i] + d411 * k11[i] + d412 * k12[i] + d413 * k13[i] +
                         d414 * k14[i] + d415 * k15[i] + d416 * k16[i]);
      cont_[4][i] = h * (d51 * k1[i] + d56 * k6[i] + d57 * k7[i] + d58 * k8[i] + d59 * k9[i] +
                         d510 * k10[i] + d511 * k11[i] + d512 * k12[i] + d513 * k13[i] +
                         d514 * k14[i] + d515 * k15[i] + d516 * k16[i]);
      cont_[5][i] = h * (d61 * k1[i] + d66 * k6[i] + d67 * k7[i] + d68 * k8[i] + d69 * k9[i] +
                         d610 * k10[i] + d611 * k11[i] + d612 * k12[i] + d613 * k13[i] +
                         d614 * k14[i] + d615 * k15[i] + d616 * k16[i]);
      cont_[6][i] = h * (d71 * k1[i] + d76 * k6[i] + d77 * k7[i] + d78 * k8[i] + d79 * k9[i] +
                         d710 * k10[i] + d711 * k11[i] + d712 * k12[i] + d713 * k13[i] +
                         d714 * k14[i] + d715 * k15[i] + d716 * k16[i]);
    }
    dense_ready_ = true;
  }

  double abs_tol_, rel_tol_, max_dt_;
  std::size_t error_components_ = 0;  // 0: all
  bool max_norm_ = false;
  double t_end_ = std::numeric_limits<double>::infinity();
  std::size_t n_ = 0;
  State x_{}, x_old_{}, x_trial_{};
  mutable State y_stage_{};
  mutable std::array<State, 16> k_{};   // stages 1..16 of the last step (14..16 lazily)
  mutable std::array<State, 7> cont_{};  // dense output coefficients of the last step
  double t_ = 0.0, t_old_ = 0.0;
  double h_ = 0.0;       // next trial step
  double step_h_ = 0.0;  // size of the last accepted step
  double fac_old_ = 1e-4;
  bool have_k1_ = false;
  bool k1_in_k13_ = false;    // f at the current point is in k_[12] (moved to k_[0] later)
  bool stages_valid_ = false;  // k_ holds stages 1..13 of the last accepted step
  bool reject_ = false;
  mutable bool dense_ready_ = false;
  long accepted_steps_ = 0, rejected_steps_ = 0;
  alignas(std::max_align_t) mutable unsigned char system_storage_[kSystemStorage] = {};
  void (*call_)(void*, const State&, State&, double) = nullptr;
};

}  // namespace gaitcycle::detail
