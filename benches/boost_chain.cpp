// The 100-ball chain of the paper's Sec. III with Boost.Odeint, for comparison with
// `solitary simulate --n 1.5 --balls 100`. Not part of the test suite (needs a C++ compiler
// and Boost's headers: `apt-get install -y libboost-dev`).
//
//     g++ -O3 -march=native -std=c++17 -o /tmp/boost_chain benches/boost_chain.cpp
//     /tmp/boost_chain            # one run: wall time of the integration, energy error
//     hyperfine -N --warmup 5 /tmp/boost_chain 'target/release/solitary simulate --n 1.5 --balls 100'
//
// Displacements and velocities, u_i'' = [u_(i-1) - u_i]_+^n - [u_i - u_(i+1)]_+^n with
// n = 1.5, ball 1 struck at velocity 1, everything else at rest; runge_kutta_dopri5 made a
// controlled stepper by make_controlled with abs = rel = 1e-13, integrate_adaptive from 0 to
// 150 (past the time solitary needs for every contact to open). Like SciPy, odeint steps
// straight across contact openings, where the force law loses smoothness.

#include <boost/numeric/odeint.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

namespace odeint = boost::numeric::odeint;

using State = std::vector<double>;

constexpr int N = 100;
constexpr double n = 1.5;

static double force(double x) { return x > 0.0 ? std::pow(x, n) : 0.0; }

static void rhs(const State &y, State &dy, double) {
    const double *u = y.data();
    const double *v = y.data() + N;
    double *du = dy.data();
    double *dv = dy.data() + N;
    for (int i = 0; i < N; ++i) du[i] = v[i];
    double behind = 0.0;
    for (int i = 0; i < N; ++i) {
        double ahead = i + 1 < N ? force(u[i] - u[i + 1]) : 0.0;
        dv[i] = behind - ahead;
        behind = ahead;
    }
}

static double energy(const State &y) {
    double e = 0.0;
    for (int i = 0; i < N; ++i) e += 0.5 * y[N + i] * y[N + i];
    for (int i = 0; i + 1 < N; ++i) {
        double x = y[i] - y[i + 1];
        if (x > 0.0) e += std::pow(x, n + 1.0) / (n + 1.0);
    }
    return e;
}

int main() {
    State y(2 * N, 0.0);
    y[N] = 1.0;
    const double e0 = energy(y);
    auto stepper = odeint::make_controlled(1e-13, 1e-13, odeint::runge_kutta_dopri5<State>());
    auto start = std::chrono::steady_clock::now();
    size_t steps = odeint::integrate_adaptive(stepper, rhs, y, 0.0, 150.0, 0.01);
    auto elapsed = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start);
    std::printf("boost odeint dopri5, tol 1e-13: integration %.2f ms, %zu steps, energy error %.2e, "
                "v1 = %.6f, v100 = %.6f\n",
                elapsed.count(), steps, (energy(y) - e0) / e0, y[N], y[2 * N - 1]);
    return 0;
}
