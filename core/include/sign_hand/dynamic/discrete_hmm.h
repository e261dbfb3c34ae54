// One discrete hidden Markov model lambda = (A, B, pi) (thesis 5.4.1, eq. 11-13): the
// forward algorithm for P(O | lambda) and Baum-Welch re-estimation over several observation
// sequences of any lengths, both with Rabiner's scaling (alpha normalised per step, the log
// likelihood the sum of the log normalisers), so long sequences do not underflow.
//
// Left-right models (thesis: "model = left-right, delta = 1"): state i may only stay or move
// forward by at most delta states, and the chain starts in state 0. Baum-Welch keeps every
// zero of A and pi at zero (a zero transition has zero expected count), so the structure
// survives training.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace sign_hand::core {

class DiscreteHmm {
 public:
  DiscreteHmm() = default;
  // All-zero parameters, to be filled with setters (tests, model files).
  DiscreteHmm(int states, int symbols);
  // GRT's initialisation: every allowed entry uniform in [0.9, 1], rows normalised (no entry
  // starts near zero). delta < 1: ergodic (every transition allowed, pi random).
  static DiscreteHmm random(int states, int symbols, int delta, std::mt19937& rng);

  int states() const { return states_; }
  int symbols() const { return symbols_; }
  double a(int i, int j) const { return a_[static_cast<std::size_t>(i) * states_ + j]; }
  double b(int i, int k) const { return b_[static_cast<std::size_t>(i) * symbols_ + k]; }
  double pi(int i) const { return pi_[i]; }
  void setA(int i, int j, double v) { a_[static_cast<std::size_t>(i) * states_ + j] = v; }
  void setB(int i, int k, double v) { b_[static_cast<std::size_t>(i) * symbols_ + k] = v; }
  void setPi(int i, double v) { pi_[i] = v; }

  // log P(O | lambda) by the scaled forward algorithm; -inf if the sequence is impossible.
  // Symbols must be in [0, symbols()) (std::invalid_argument otherwise). `alpha` is scratch
  // (2 x states values; reused, so repeated calls do not allocate).
  double logLikelihood(const int* observations, int length, std::vector<double>* alpha) const;
  double logLikelihood(const std::vector<int>& observations) const;

  // Baum-Welch over all sequences jointly (their expected counts are pooled), until the
  // total log-likelihood improves by less than min_improvement or max_iterations pass.
  // Each re-estimated emission row b is replaced by floor + (1 - symbols * floor) b, so every
  // probability is at least emission_floor and a symbol unseen in training does not make a
  // gesture impossible; 0 disables the floor (pure EM, monotone). Returns the total log-likelihood
  // before each iteration and after the last. Throws std::invalid_argument for an empty set or a
  // bad symbol.
  std::vector<double> train(const std::vector<std::vector<int>>& sequences, int max_iterations,
                            double min_improvement, double emission_floor);

 private:
  int states_ = 0;
  int symbols_ = 0;
  std::vector<double> a_, b_, pi_;
};

}  // namespace sign_hand::core
