#include "sign_hand/classify/linear_ovo_svm.h"

#include <svm.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "sign_hand/classify/feature_scaling.h"

namespace sign_hand::core {
namespace {

constexpr int kMaxPairs = kMaxPostureClasses * (kMaxPostureClasses - 1) / 2;
constexpr int kMaxPaddedPairs = (kMaxPairs + LinearOvoSvm::kPairBlock - 1) /
                                LinearOvoSvm::kPairBlock * LinearOvoSvm::kPairBlock;
// libsvm's clamp of pairwise probabilities (svm_predict_probability).
constexpr double kMinProb = 1e-7;

// libsvm's sigmoid_predict followed by its clamp, bit for bit, without its branch (the sign
// of A f + B is a coin toss per pair, and mispredictions cost more than the arithmetic):
//   fApB >= 0: exp(-fApB) / (1.0 + exp(-fApB))      fApB < 0: 1.0 / (1 + exp(fApB))
// are both num / (1 + e) with e = exp(-|fApB|), the same exp() argument and division.
inline double pairwiseProbability(double decision, double a, double b) {
  const double fApB = decision * a + b;
  const double e = std::exp(-std::fabs(fApB));
  const double s = (fApB >= 0 ? e : 1.0) / (1.0 + e);
  return std::min(std::max(s, kMinProb), 1 - kMinProb);
}

// Two doubles per SSE2 register; element-wise arithmetic, so each lane computes exactly what
// the scalar expression would. may_alias: the vectors are views of double arrays.
typedef double Double2 __attribute__((vector_size(16), __may_alias__));

// libsvm 3.24 multiclass_probability (Wu, Lin and Weng 2004, method 2): the same
// initialisation, sweep order, stopping rule and iteration limit, and the same expressions,
// with deviations at the rounding level only (~1e-16 relative; the tests bound the total at
// 1e-9, measured ~1e-12): the divisions by Q[t][t] and by (1 + diff) are multiplications by
// reciprocals (libsvm's k^2 divisions per sweep dominated its cost). Rows are padded with
// zeros to an even length so the per-sweep row updates run two lanes at a time; padding
// lanes stay exactly 0 and never reach the result.
void multiclassProbability(int k, const double* r, double* p_out) {
  const int kp = (k + 1) & ~1;  // row stride, even
  const int lanes = kp / 2;
  alignas(16) double Q[kMaxPostureClasses * kMaxPostureClasses];
  alignas(16) double Qp_data[kMaxPostureClasses];
  alignas(16) double p_data[kMaxPostureClasses];
  const int max_iter = std::max(100, k);
  const double eps = 0.005 / k;
  for (int t = 0; t < k; ++t) {
    p_data[t] = 1.0 / k;
    double* Qt = Q + t * kp;
    // Q[t][t] summed in a register (same order as libsvm's Q[t][t] +=): through memory, each
    // addition would wait for the previous store.
    double diag = 0;
    for (int j = 0; j < t; ++j) {
      diag += r[j * k + t] * r[j * k + t];
      Qt[j] = Q[j * kp + t];
    }
    for (int j = t + 1; j < k; ++j) {
      diag += r[j * k + t] * r[j * k + t];
      Qt[j] = -r[j * k + t] * r[t * k + j];
    }
    Qt[t] = diag;
    for (int j = k; j < kp; ++j) Qt[j] = 0.0;
  }
  for (int j = k; j < kp; ++j) {
    p_data[j] = 0.0;
    Qp_data[j] = 0.0;
    for (int i = 0; i < kp; ++i) Q[j * kp + i] = 0.0;
  }
  // The sweep divides by Q[t][t], which never changes: one reciprocal per class, up front,
  // keeps a division off the sweep's serial dependency chain.
  double inv_diag[kMaxPostureClasses];
  for (int t = 0; t < k; ++t) inv_diag[t] = 1.0 / Q[t * kp + t];
  Double2* const qp2 = reinterpret_cast<Double2*>(Qp_data);
  Double2* const p2 = reinterpret_cast<Double2*>(p_data);
  for (int iter = 0; iter < max_iter; ++iter) {
    // Stopping condition; Qp and pQp recomputed for numerical accuracy (as libsvm).
    // Qp[t] = sum_j Q[t][j] p[j], summed over j in libsvm's order; Q is symmetric, so row j
    // holds column j and all t advance together, two lanes at a time.
    for (int v = 0; v < lanes; ++v) qp2[v] = Double2{0.0, 0.0};
    for (int j = 0; j < k; ++j) {
      const Double2 pj = {p_data[j], p_data[j]};
      const Double2* const qj = reinterpret_cast<const Double2*>(Q + j * kp);
      for (int v = 0; v < lanes; ++v) qp2[v] += qj[v] * pj;
    }
    double pQp = 0;
    for (int t = 0; t < k; ++t) pQp += p_data[t] * Qp_data[t];
    double max_error = 0;
    for (int t = 0; t < k; ++t) {
      const double error = std::fabs(Qp_data[t] - pQp);
      if (error > max_error) max_error = error;
    }
    if (max_error < eps) break;
    for (int t = 0; t < k; ++t) {
      const double* Qt = Q + t * kp;
      const double diff = (-Qp_data[t] + pQp) * inv_diag[t];
      p_data[t] += diff;
      const double inv = 1.0 / (1 + diff);
      pQp = (pQp + diff * (diff * Qt[t] + 2 * Qp_data[t])) * inv * inv;
      const Double2 d2 = {diff, diff};
      const Double2 inv2 = {inv, inv};
      const Double2* const qt2 = reinterpret_cast<const Double2*>(Qt);
      for (int v = 0; v < lanes; ++v) {
        qp2[v] = (qp2[v] + d2 * qt2[v]) * inv2;
        p2[v] *= inv2;
      }
    }
  }
  for (int t = 0; t < k; ++t) p_out[t] = p_data[t];
}

}  // namespace

LinearOvoSvm::LinearOvoSvm(const svm_model& m, const FeatureScaling& scaling) {
  if (m.param.svm_type != C_SVC || m.param.kernel_type != LINEAR)
    throw std::invalid_argument(
        "fast SVM: only C-SVC models with a linear kernel can be collapsed");
  if (m.nr_class < 2 || m.nr_class > kMaxPostureClasses)
    throw std::invalid_argument("fast SVM: " + std::to_string(m.nr_class) +
                                " classes, supported 2.." + std::to_string(kMaxPostureClasses));
  if (!m.probA || !m.probB)
    throw std::invalid_argument("fast SVM: the model has no probability information");
  classes_ = m.nr_class;
  dimension_ = scaling.dimension();
  pairs_ = classes_ * (classes_ - 1) / 2;
  class_index_.assign(m.label, m.label + classes_);
  for (int c : class_index_)
    if (c < 0 || c >= classes_)
      throw std::invalid_argument("fast SVM: libsvm labels must be class indices");

  std::vector<int> start(classes_, 0);
  for (int i = 1; i < classes_; ++i) start[i] = start[i - 1] + m.nSV[i - 1];

  stride_ = (pairs_ + kPairBlock - 1) / kPairBlock * kPairBlock;
  weight_.assign(static_cast<std::size_t>(dimension_) * stride_, 0.0);  // padding stays 0
  bias_.assign(stride_, 0.0);
  prob_a_.assign(m.probA, m.probA + pairs_);
  prob_b_.assign(m.probB, m.probB + pairs_);
  pair_first_.resize(pairs_);
  pair_second_.resize(pairs_);

  std::vector<double> w(dimension_);
  auto addSupportVectors = [&](const double* coef, int first, int count) {
    for (int s = first; s < first + count; ++s)
      for (const svm_node* n = m.SV[s]; n->index != -1; ++n) {
        if (n->index < 1 || n->index > dimension_)
          throw std::invalid_argument("fast SVM: support vector index " + std::to_string(n->index) +
                                      " outside the feature dimension");
        w[n->index - 1] += coef[s] * n->value;
      }
  };
  int p = 0;
  for (int i = 0; i < classes_; ++i)
    for (int j = i + 1; j < classes_; ++j, ++p) {
      // svm_predict_values: class i's vectors weigh with sv_coef[j-1], class j's with sv_coef[i].
      std::fill(w.begin(), w.end(), 0.0);
      addSupportVectors(m.sv_coef[j - 1], start[i], m.nSV[i]);
      addSupportVectors(m.sv_coef[i], start[j], m.nSV[j]);
      double b = -m.rho[p];
      for (int d = 0; d < dimension_; ++d) {
        weight_[static_cast<std::size_t>(d) * stride_ + p] = w[d] * scaling.gain(d);
        b += w[d] * scaling.offset(d);
      }
      bias_[p] = b;
      pair_first_[p] = i;
      pair_second_[p] = j;
    }
}

void LinearOvoSvm::paddedDecisionValues(const double* x, double* dec) const {
  // dec = W x + b, eight pairs at a time held in four two-lane registers while the features
  // stream past; the weights are dimension-major with a padded stride, so each block's
  // weights for one feature are contiguous. Per pair: b + w_0 x_0 + w_1 x_1 + ... in order.
  const Double2* const b2 = reinterpret_cast<const Double2*>(bias_.data());
  Double2* const out = reinterpret_cast<Double2*>(dec);
  const int row = stride_ / 2;  // Double2 per feature row
  for (int blk = 0; blk < row; blk += kPairBlock / 2) {
    Double2 a0 = b2[blk], a1 = b2[blk + 1], a2 = b2[blk + 2], a3 = b2[blk + 3];
    const Double2* w = reinterpret_cast<const Double2*>(weight_.data()) + blk;
    for (int d = 0; d < dimension_; ++d, w += row) {
      const Double2 xd = {x[d], x[d]};
      a0 += w[0] * xd;
      a1 += w[1] * xd;
      a2 += w[2] * xd;
      a3 += w[3] * xd;
    }
    out[blk] = a0;
    out[blk + 1] = a1;
    out[blk + 2] = a2;
    out[blk + 3] = a3;
  }
}

void LinearOvoSvm::decisionValues(const double* x, double* dec) const {
  alignas(16) double padded[kMaxPaddedPairs];
  paddedDecisionValues(x, padded);
  std::copy(padded, padded + pairs_, dec);
}

int LinearOvoSvm::predictLabel(const double* x) const {
  alignas(16) double dec[kMaxPaddedPairs];
  paddedDecisionValues(x, dec);
  // svm_predict_values' vote: a positive decision votes for the pair's first class, anything
  // else for the second. Pairs run (0,1), (0,2), ..., (1,2), ...: class i's own count stays
  // in a register through its row instead of bouncing through memory.
  int vote[kMaxPostureClasses] = {};
  int p = 0;
  for (int i = 0; i < classes_; ++i) {
    int vi = vote[i];
    for (int j = i + 1; j < classes_; ++j, ++p) {
      const int win = dec[p] > 0;
      vi += win;
      vote[j] += 1 - win;
    }
    vote[i] = vi;
  }
  int best = 0;
  for (int c = 1; c < classes_; ++c)
    if (vote[c] > vote[best]) best = c;
  return class_index_[best];
}

int LinearOvoSvm::predictProbability(const double* x, double* probability) const {
  alignas(16) double dec[kMaxPaddedPairs];
  paddedDecisionValues(x, dec);
  const int k = classes_;
  double p[kMaxPostureClasses];
  if (k == 2) {
    const double r01 = pairwiseProbability(dec[0], prob_a_[0], prob_b_[0]);
    p[0] = r01;
    p[1] = 1 - r01;
  } else {
    double r[kMaxPostureClasses * kMaxPostureClasses];
    for (int q = 0; q < pairs_; ++q) {
      const int i = pair_first_[q], j = pair_second_[q];
      r[i * k + j] = pairwiseProbability(dec[q], prob_a_[q], prob_b_[q]);
      r[j * k + i] = 1 - r[i * k + j];
    }
    multiclassProbability(k, r, p);
  }
  int best = 0;
  for (int c = 1; c < k; ++c)
    if (p[c] > p[best]) best = c;
  for (int c = 0; c < k; ++c) probability[class_index_[c]] = p[c];
  return class_index_[best];
}

}  // namespace sign_hand::core
