#include "sign_hand/dynamic/discrete_hmm.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace sign_hand::core {
namespace {

constexpr double kNegInf = -std::numeric_limits<double>::infinity();

void normaliseRows(std::vector<double>* m, int rows, int cols) {
  for (int r = 0; r < rows; ++r) {
    double sum = 0.0;
    for (int c = 0; c < cols; ++c) sum += (*m)[static_cast<std::size_t>(r) * cols + c];
    if (sum > 0.0)
      for (int c = 0; c < cols; ++c) (*m)[static_cast<std::size_t>(r) * cols + c] /= sum;
  }
}

}  // namespace

DiscreteHmm::DiscreteHmm(int states, int symbols) : states_(states), symbols_(symbols) {
  if (states < 1 || symbols < 1)
    throw std::invalid_argument("HMM: states and symbols must be >= 1");
  a_.assign(static_cast<std::size_t>(states) * states, 0.0);
  b_.assign(static_cast<std::size_t>(states) * symbols, 0.0);
  pi_.assign(states, 0.0);
}

DiscreteHmm DiscreteHmm::random(int states, int symbols, int delta, std::mt19937& rng) {
  DiscreteHmm h(states, symbols);
  std::uniform_real_distribution<double> u(0.9, 1.0);
  const bool left_right = delta >= 1;
  for (int i = 0; i < states; ++i) {
    for (int j = 0; j < states; ++j)
      if (!left_right || (j >= i && j <= i + delta)) h.setA(i, j, u(rng));
    for (int k = 0; k < symbols; ++k) h.setB(i, k, u(rng));
    h.setPi(i, left_right ? (i == 0 ? 1.0 : 0.0) : u(rng));
  }
  normaliseRows(&h.a_, states, states);
  normaliseRows(&h.b_, states, symbols);
  normaliseRows(&h.pi_, 1, states);
  return h;
}

double DiscreteHmm::logLikelihood(const int* obs, int length, std::vector<double>* scratch) const {
  if (length < 1) throw std::invalid_argument("HMM: empty observation sequence");
  const int n = states_;
  scratch->resize(static_cast<std::size_t>(2) * n);
  double* alpha = scratch->data();
  double* next = alpha + n;
  double log_p = 0.0;
  for (int t = 0; t < length; ++t) {
    const int o = obs[t];
    if (o < 0 || o >= symbols_)
      throw std::invalid_argument("HMM: symbol " + std::to_string(o) + " out of range");
    double sum = 0.0;
    for (int j = 0; j < n; ++j) {
      double in = 0.0;
      if (t == 0) {
        in = pi_[j];
      } else {
        for (int i = 0; i < n; ++i) in += alpha[i] * a(i, j);
      }
      next[j] = in * b(j, o);
      sum += next[j];
    }
    if (!(sum > 0.0)) return kNegInf;
    for (int j = 0; j < n; ++j) alpha[j] = next[j] / sum;
    log_p += std::log(sum);
  }
  return log_p;
}

double DiscreteHmm::logLikelihood(const std::vector<int>& observations) const {
  std::vector<double> scratch;
  return logLikelihood(observations.data(), static_cast<int>(observations.size()), &scratch);
}

std::vector<double> DiscreteHmm::train(const std::vector<std::vector<int>>& sequences,
                                       int max_iterations, double min_improvement,
                                       double emission_floor) {
  if (sequences.empty()) throw std::invalid_argument("HMM training: no sequences");
  for (const auto& s : sequences) {
    if (s.empty()) throw std::invalid_argument("HMM training: an empty sequence");
    for (int o : s)
      if (o < 0 || o >= symbols_) throw std::invalid_argument("HMM training: symbol out of range");
  }
  if (!(emission_floor >= 0.0 && emission_floor * symbols_ < 1.0))
    throw std::invalid_argument("HMM training: emission floor must be in [0, 1 / symbols)");
  const int n = states_, m = symbols_;
  std::vector<double> history;
  std::vector<double> alpha, beta, c;  // scaled forward / backward variables, normalisers
  std::vector<double> a_num, a_den, b_num, b_den, pi_num;
  for (int iter = 0; iter <= max_iterations; ++iter) {
    a_num.assign(static_cast<std::size_t>(n) * n, 0.0);
    a_den.assign(n, 0.0);
    b_num.assign(static_cast<std::size_t>(n) * m, 0.0);
    b_den.assign(n, 0.0);
    pi_num.assign(n, 0.0);
    double total = 0.0;
    for (const auto& o : sequences) {
      const int T = static_cast<int>(o.size());
      alpha.assign(static_cast<std::size_t>(T) * n, 0.0);
      beta.assign(static_cast<std::size_t>(T) * n, 0.0);
      c.assign(T, 0.0);
      // Forward, alpha_t normalised to sum 1; c[t] is the normaliser (the step's likelihood).
      for (int t = 0; t < T; ++t) {
        double sum = 0.0;
        for (int j = 0; j < n; ++j) {
          double in = 0.0;
          if (t == 0)
            in = pi_[j];
          else
            for (int i = 0; i < n; ++i)
              in += alpha[static_cast<std::size_t>(t - 1) * n + i] * a(i, j);
          alpha[static_cast<std::size_t>(t) * n + j] = in * b(j, o[t]);
          sum += alpha[static_cast<std::size_t>(t) * n + j];
        }
        if (!(sum > 0.0)) {
          total = kNegInf;
          break;
        }
        c[t] = sum;
        for (int j = 0; j < n; ++j) alpha[static_cast<std::size_t>(t) * n + j] /= sum;
        total += std::log(sum);
      }
      if (total == kNegInf) break;
      // Backward with the same normalisers: alpha_t(i) beta_t(i) is then the posterior
      // gamma_t(i), and alpha_t(i) a_ij b_j(o_t+1) beta_t+1(j) / c_t+1 is xi_t(i, j).
      for (int i = 0; i < n; ++i) beta[static_cast<std::size_t>(T - 1) * n + i] = 1.0;
      for (int t = T - 2; t >= 0; --t)
        for (int i = 0; i < n; ++i) {
          double s = 0.0;
          for (int j = 0; j < n; ++j)
            s += a(i, j) * b(j, o[t + 1]) * beta[static_cast<std::size_t>(t + 1) * n + j];
          beta[static_cast<std::size_t>(t) * n + i] = s / c[t + 1];
        }
      for (int t = 0; t < T; ++t)
        for (int i = 0; i < n; ++i) {
          const double gamma = alpha[static_cast<std::size_t>(t) * n + i] *
                               beta[static_cast<std::size_t>(t) * n + i];
          if (t == 0) pi_num[i] += gamma;
          b_num[static_cast<std::size_t>(i) * m + o[t]] += gamma;
          b_den[i] += gamma;
          if (t + 1 < T) {
            a_den[i] += gamma;
            for (int j = 0; j < n; ++j)
              a_num[static_cast<std::size_t>(i) * n + j] +=
                  alpha[static_cast<std::size_t>(t) * n + i] * a(i, j) * b(j, o[t + 1]) *
                  beta[static_cast<std::size_t>(t + 1) * n + j] / c[t + 1];
          }
        }
    }
    history.push_back(total);
    if (total == kNegInf) break;  // the model cannot explain the data; keep it as it is
    if (iter == max_iterations) break;
    if (history.size() >= 2 && total - history[history.size() - 2] < min_improvement) break;
    // M-step. A state never visited (zero expected count) keeps its old row.
    for (int i = 0; i < n; ++i) {
      if (a_den[i] > 0.0)
        for (int j = 0; j < n; ++j)
          setA(i, j, a_num[static_cast<std::size_t>(i) * n + j] / a_den[i]);
      if (b_den[i] > 0.0) {
        // floor + (1 - symbols * floor) * estimate: every entry >= floor, the row sums to 1.
        const double keep = 1.0 - m * emission_floor;
        for (int k = 0; k < m; ++k)
          setB(i, k,
               emission_floor + keep * (b_num[static_cast<std::size_t>(i) * m + k] / b_den[i]));
      }
    }
    normaliseRows(&a_, n, n);
    for (int i = 0; i < n; ++i) pi_[i] = pi_num[i] / static_cast<double>(sequences.size());
    normaliseRows(&pi_, 1, n);
  }
  return history;
}

}  // namespace sign_hand::core
