#pragma once
/// EASY OC, optimal controller (seed Vol. II §4.7; its theory, Reference 2 §4.5 and Volume IV,
/// is not available: this is the standard linear-quadratic state-feedback regulator, Kwakernaak
/// & Sivan, "Linear Optimal Control Systems", 1972, ch. 3; integral action as in Anderson &
/// Moore, "Optimal Control: Linear Quadratic Methods", 1990, §10.1):
///
///   u_j = u_trim,j − Σ_k K_jk·(x_k − x_trim,k) − Σ_i K_j,N+i·z_i        j = 1..M
///   d(z_i)/dt = x_{integrated[i]} − x_trim,integrated[i]                 i = 1..P
///
/// The N measured inputs x1..xN are wired from the plant's states (or outputs), the M outputs
/// u1..uM drive the plant's inputs. The gain K is M × (N + P); easy::lqr (easy/analysis/lqr.hpp)
/// computes it from a model's linearization and weights, and easy::optimal_controller_params
/// turns the design into these parameters. With P = 0 the controller is the proportional
/// regulator about (x_trim, u_trim) (the seed's "control" use); with P integrators on held
/// variables the closed loop can only come to rest where those variables equal their x_trim,
/// whatever u_trim was guessed, so a simulation of the closed loop finds the trim (the seed's
/// "trim" use; see docs/analyses.md, "Optimal control (OC)").
///
/// ports   in: x1..xN [unit of the measured variable]
///         state: z1..zP [unit of x_integrated[i] · s]
///         out: u1..uM [unit of the plant input]
/// params  gain (K, M rows of N + P) [table, u/x], x_trim (N) [table], u_trim (M) [table],
///         integrated (P indices into x, 0-based) [table]

#include <array>
#include <cmath>
#include <cstddef>
#include <string>
#include <utility>

#include "easy/core/component.hpp"
#include "easy/core/errors.hpp"
#include "easy/core/ports.hpp"

namespace easy {

template <class T, std::size_t N, std::size_t M, std::size_t P = 0>
class optimal_controller {
  static_assert(N >= 1 && M >= 1,
                "easy::optimal_controller: N (measured inputs) and M (outputs) must be at least 1");
  static_assert(P <= N, "easy::optimal_controller: at most N integrators (P <= N)");

 public:
  static constexpr component_info info{"optimal_controller", "OC", "easy"};

  template <std::size_t K>
  static constexpr input<indexed_name<"x", K>, "any"> x{};
  template <std::size_t K>
  static constexpr state<indexed_name<"z", K>, "any*s"> z{};
  template <std::size_t K>
  static constexpr output<indexed_name<"u", K>, "any"> u{};

  static constexpr auto ports = []<std::size_t... I, std::size_t... J, std::size_t... L>(
                                    std::index_sequence<I...>, std::index_sequence<J...>,
                                    std::index_sequence<L...>) {
    return port_list{x<I + 1>..., z<L + 1>..., u<J + 1>...};
  }(std::make_index_sequence<N>{}, std::make_index_sequence<M>{}, std::make_index_sequence<P>{});

  struct params {
    std::array<std::array<double, N + P>, M> gain{};  ///< K: row j for u_j, columns x1..xN, z1..zP
    std::array<double, N> x_trim{};                   ///< the operating point of the measured inputs
    std::array<double, M> u_trim{};                   ///< the outputs at the operating point
    std::array<std::size_t, P> integrated{};          ///< integrator i integrates x_{integrated[i]+1}
  };
  static constexpr parameter_table<4> parameter_info{
      {{"gain", "table"}, {"x_trim", "table"}, {"u_trim", "table"}, {"integrated", "table"}}};

  explicit optimal_controller(const params& p = {}) : p_(p) {
    for (std::size_t j = 0; j < M; ++j)
      for (std::size_t k = 0; k < N + P; ++k)
        require_finite(info, "gain[" + std::to_string(j) + "][" + std::to_string(k) + "]",
                       p.gain[j][k]);
    for (std::size_t k = 0; k < N; ++k)
      require_finite(info, "x_trim[" + std::to_string(k) + "]", p.x_trim[k]);
    for (std::size_t j = 0; j < M; ++j)
      require_finite(info, "u_trim[" + std::to_string(j) + "]", p.u_trim[j]);
    for (std::size_t i = 0; i < P; ++i) {
      const std::string name = "integrated[" + std::to_string(i) + "]";
      require(info, p.integrated[i] < N, name, p.integrated[i],
              "each integrator must integrate one of the N measured inputs (an index 0..N-1)");
      for (std::size_t l = 0; l < i; ++l)
        require(info, p.integrated[l] != p.integrated[i], name, p.integrated[i],
                "two integrators must not integrate the same measured input");
    }
  }
  [[nodiscard]] const params& parameters() const { return p_; }

  template <class Ctx>
  void outputs(Ctx& c) const {
    std::array<T, N> dx{};
    [&]<std::size_t... K>(std::index_sequence<K...>) {
      ((dx[K] = c[x<K + 1>] - p_.x_trim[K]), ...);
    }(std::make_index_sequence<N>{});
    [&]<std::size_t... J>(std::index_sequence<J...>) {
      ((c[u<J + 1>] = command(c, J, dx)), ...);
    }(std::make_index_sequence<M>{});
  }

  template <class Ctx>
  void derivatives(Ctx& c) const {
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      ((c.derivative(z<I + 1>) = measured(c, p_.integrated[I]) - p_.x_trim[p_.integrated[I]]), ...);
    }(std::make_index_sequence<P>{});
  }

 private:
  template <class Ctx>
  T command(const Ctx& c, std::size_t j, const std::array<T, N>& dx) const {
    T v = p_.u_trim[j];
    for (std::size_t k = 0; k < N; ++k) v -= p_.gain[j][k] * dx[k];
    [&]<std::size_t... I>(std::index_sequence<I...>) {
      ((v -= p_.gain[j][N + I] * c[z<I + 1>]), ...);
    }(std::make_index_sequence<P>{});
    return v;
  }
  template <class Ctx>
  static T measured(const Ctx& c, std::size_t k) {
    T v = 0;
    [&]<std::size_t... K>(std::index_sequence<K...>) {
      ((k == K ? (v = c[x<K + 1>], 0) : 0), ...);
    }(std::make_index_sequence<N>{});
    return v;
  }

  params p_;
};

}  // namespace easy
