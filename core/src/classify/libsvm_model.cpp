#include "sign_hand/classify/libsvm_model.h"

#include <svm.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <new>
#include <sstream>
#include <stdexcept>

#include "sign_hand/classify/model_file.h"
#include "sign_hand/classify/prediction.h"

namespace sign_hand::core {
namespace {

void printNothing(const char*) {}

std::vector<std::string> splitWords(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  std::string w;
  while (in >> w) out.push_back(w);
  return out;
}

bool parseInt(const std::string& w, long long* v) {
  const auto r = std::from_chars(w.data(), w.data() + w.size(), *v);
  return r.ec == std::errc() && r.ptr == w.data() + w.size();
}

std::string echo(const std::string& s) {
  std::string out;
  for (char c : s.substr(0, 40)) {
    const auto u = static_cast<unsigned char>(c);
    out += (u >= 0x20 && u < 0x7f) ? c : '?';
  }
  return "'" + out + (s.size() > 40 ? "...'" : "'");
}

template <typename T>
T* allocate(std::size_t n) {
  // libsvm frees with free(): allocate with malloc. calloc zeroes pointer arrays so a model
  // freed half-built never frees garbage.
  T* p = static_cast<T*>(std::calloc(n ? n : 1, sizeof(T)));
  if (!p) throw std::bad_alloc();
  return p;
}

}  // namespace

void LibsvmModelDeleter::operator()(svm_model* model) const {
  if (model) svm_free_and_destroy_model(&model);
}

void silenceLibsvm() { svm_set_print_string_function(&printNothing); }

void toLibsvmNodes(const double* x, int dimension, svm_node* nodes) {
  for (int d = 0; d < dimension; ++d) {
    nodes[d].index = d + 1;
    nodes[d].value = x[d];
  }
  nodes[dimension].index = -1;
  nodes[dimension].value = 0.0;
}

std::string libsvmModelText(const svm_model& model) {
  const char* dir = std::getenv("TMPDIR");
  std::string pattern = std::string(dir && *dir ? dir : "/tmp") + "/sign_hand_libsvm_XXXXXX";
  std::vector<char> name(pattern.begin(), pattern.end());
  name.push_back('\0');
  const int fd = ::mkstemp(name.data());
  if (fd < 0)
    throw std::runtime_error("cannot create a temporary file for the libsvm model: " +
                             std::string(std::strerror(errno)));
  ::close(fd);
  const std::string path(name.data());
  const int rc = svm_save_model(path.c_str(), &model);
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  in.close();
  std::remove(path.c_str());
  if (rc != 0 || text.str().empty())
    throw std::runtime_error("svm_save_model failed writing " + path);
  return text.str();
}

LibsvmModelPtr parseLibsvmModel(const std::vector<std::string>& lines, int first_line,
                                const std::string& path, int dimension, int class_count) {
  auto fail = [&](std::size_t i, const std::string& m) -> void {
    throw ModelFileError(path + ":" + std::to_string(first_line + static_cast<int>(i)) +
                         ": [libsvm] " + m);
  };
  if (class_count < 2 || class_count > kMaxPostureClasses)
    throw ModelFileError(path + ": [libsvm] class count " + std::to_string(class_count) +
                         " outside [2, " + std::to_string(kMaxPostureClasses) + "]");
  const int pairs = class_count * (class_count - 1) / 2;

  // Header: "key values..." lines up to "SV".
  std::map<std::string, std::pair<std::vector<std::string>, std::size_t>> header;
  std::size_t i = 0;
  bool sv_seen = false;
  for (; i < lines.size(); ++i) {
    const std::vector<std::string> w = splitWords(lines[i]);
    if (w.empty()) fail(i, "blank line in the libsvm header");
    if (w[0] == "SV") {
      if (w.size() != 1) fail(i, "'SV' takes no values");
      sv_seen = true;
      ++i;
      break;
    }
    static const char* const kKnown[] = {"svm_type", "kernel_type", "nr_class", "total_sv", "rho",
                                         "label",    "probA",       "probB",    "nr_sv"};
    bool known = false;
    for (const char* k : kKnown) known = known || w[0] == k;
    if (!known)
      fail(i, "unexpected libsvm header entry " + echo(w[0]) +
                  " (only C-SVC linear models are supported)");
    if (header.count(w[0])) fail(i, "'" + w[0] + "' appears twice");
    header[w[0]] = {std::vector<std::string>(w.begin() + 1, w.end()), i};
  }
  if (!sv_seen) fail(lines.size() ? lines.size() - 1 : 0, "truncated: no 'SV' line");

  auto values = [&](const char* key, std::size_t count) -> const std::vector<std::string>& {
    const auto it = header.find(key);
    if (it == header.end()) fail(i - 1, std::string("missing '") + key + "'");
    if (it->second.first.size() != count)
      fail(it->second.second, std::string("'") + key + "' needs " + std::to_string(count) +
                                  " values, has " + std::to_string(it->second.first.size()));
    return it->second.first;
  };
  auto numbers = [&](const char* key, std::size_t count) {
    const std::vector<std::string>& w = values(key, count);
    std::vector<double> out(count);
    for (std::size_t k = 0; k < count; ++k)
      if (!parseModelNumber(w[k], &out[k]))
        fail(header[key].second,
             std::string("'") + key + "' value " + echo(w[k]) + " is not a finite number");
    return out;
  };
  auto integers = [&](const char* key, std::size_t count, long long min, long long max) {
    const std::vector<std::string>& w = values(key, count);
    std::vector<long long> out(count);
    for (std::size_t k = 0; k < count; ++k)
      if (!parseInt(w[k], &out[k]) || out[k] < min || out[k] > max)
        fail(header[key].second, std::string("'") + key + "' value " + echo(w[k]) +
                                     " is not an integer in [" + std::to_string(min) + ", " +
                                     std::to_string(max) + "]");
    return out;
  };

  if (values("svm_type", 1)[0] != "c_svc")
    fail(header["svm_type"].second, "svm_type must be c_svc");
  if (values("kernel_type", 1)[0] != "linear")
    fail(header["kernel_type"].second, "kernel_type must be linear");
  if (integers("nr_class", 1, 2, kMaxPostureClasses)[0] != class_count)
    fail(header["nr_class"].second, "nr_class " + values("nr_class", 1)[0] +
                                        " does not match the model's " +
                                        std::to_string(class_count) + " classes");
  const long long total_sv = integers("total_sv", 1, 1, 10'000'000)[0];
  const std::vector<double> rho = numbers("rho", pairs);
  const std::vector<long long> label = integers("label", class_count, 0, class_count - 1);
  {
    std::vector<bool> seen(class_count, false);
    for (long long l : label) {
      if (seen[l]) fail(header["label"].second, "label " + std::to_string(l) + " appears twice");
      seen[l] = true;
    }
  }
  if (!header.count("probA") || !header.count("probB"))
    fail(i - 1, "no probability information (probA/probB): train with probability estimates");
  const std::vector<double> prob_a = numbers("probA", pairs);
  const std::vector<double> prob_b = numbers("probB", pairs);
  const std::vector<long long> nr_sv = integers("nr_sv", class_count, 0, total_sv);
  long long sum = 0;
  for (long long n : nr_sv) sum += n;
  if (sum != total_sv)
    fail(header["nr_sv"].second,
         "nr_sv adds up to " + std::to_string(sum) + ", total_sv is " + std::to_string(total_sv));
  if (lines.size() - i != static_cast<std::size_t>(total_sv))
    fail(lines.size() - 1 < i ? i - 1 : lines.size() - 1,
         "expected " + std::to_string(total_sv) + " support vectors, found " +
             std::to_string(lines.size() - i) +
             (lines.size() - i < static_cast<std::size_t>(total_sv) ? " (truncated)" : ""));

  // Support vectors: K-1 coefficients, then index:value pairs with increasing indices.
  const int ncoef = class_count - 1;
  std::vector<double> coef(static_cast<std::size_t>(ncoef) * total_sv);
  std::vector<std::vector<std::pair<int, double>>> sv(total_sv);
  std::size_t elements = 0;
  for (long long s = 0; s < total_sv; ++s, ++i) {
    const std::vector<std::string> w = splitWords(lines[i]);
    if (w.size() < static_cast<std::size_t>(ncoef))
      fail(i, "support vector needs " + std::to_string(ncoef) + " coefficients, has " +
                  std::to_string(w.size()));
    for (int c = 0; c < ncoef; ++c)
      if (!parseModelNumber(w[c], &coef[static_cast<std::size_t>(c) * total_sv + s]))
        fail(i, "coefficient " + echo(w[c]) + " is not a finite number");
    int last = 0;
    for (std::size_t k = ncoef; k < w.size(); ++k) {
      const std::size_t colon = w[k].find(':');
      long long index = 0;
      double value = 0.0;
      if (colon == std::string::npos || !parseInt(w[k].substr(0, colon), &index) ||
          !parseModelNumber(w[k].substr(colon + 1), &value))
        fail(i, "support vector entry " + echo(w[k]) + " is not 'index:finite-value'");
      if (index <= last || index > dimension)
        fail(i, "support vector index " + std::to_string(index) + " out of order or outside [1, " +
                    std::to_string(dimension) + "]");
      last = static_cast<int>(index);
      sv[s].emplace_back(last, value);
    }
    elements += sv[s].size() + 1;
  }

  // Build it as svm_load_model does: one x_space block owned through SV[0] (free_sv = 1).
  LibsvmModelPtr model(allocate<svm_model>(1));
  svm_model* m = model.get();
  m->param.svm_type = C_SVC;
  m->param.kernel_type = LINEAR;
  m->param.probability = 1;
  m->nr_class = class_count;
  m->l = static_cast<int>(total_sv);
  m->free_sv = 1;
  m->rho = allocate<double>(pairs);
  m->probA = allocate<double>(pairs);
  m->probB = allocate<double>(pairs);
  for (int p = 0; p < pairs; ++p) {
    m->rho[p] = rho[p];
    m->probA[p] = prob_a[p];
    m->probB[p] = prob_b[p];
  }
  m->label = allocate<int>(class_count);
  m->nSV = allocate<int>(class_count);
  for (int c = 0; c < class_count; ++c) {
    m->label[c] = static_cast<int>(label[c]);
    m->nSV[c] = static_cast<int>(nr_sv[c]);
  }
  m->sv_coef = allocate<double*>(ncoef);
  for (int c = 0; c < ncoef; ++c) {
    m->sv_coef[c] = allocate<double>(total_sv);
    for (long long s = 0; s < total_sv; ++s)
      m->sv_coef[c][s] = coef[static_cast<std::size_t>(c) * total_sv + s];
  }
  m->SV = allocate<svm_node*>(total_sv);
  svm_node* x_space = allocate<svm_node>(elements);
  std::size_t e = 0;
  for (long long s = 0; s < total_sv; ++s) {
    m->SV[s] = &x_space[e];
    for (const auto& [index, value] : sv[s]) {
      x_space[e].index = index;
      x_space[e].value = value;
      ++e;
    }
    x_space[e].index = -1;
    x_space[e].value = 0.0;
    ++e;
  }
  return model;
}

}  // namespace sign_hand::core
