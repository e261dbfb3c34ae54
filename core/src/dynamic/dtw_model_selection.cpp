#include "sign_hand/dynamic/dtw_model_selection.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

namespace sign_hand::core {
namespace {

// Per sample (of the subsample), its fold; folds named `how`.
std::vector<int> assignFolds(const std::vector<int>& labels, const std::vector<std::string>& who,
                             int classes, int folds, std::string* how) {
  std::map<std::string, int> subject_index;
  for (const std::string& s : who) subject_index.emplace(s, 0);
  std::vector<int> fold(labels.size(), 0);
  if (subject_index.size() >= 2) {
    int i = 0;
    for (auto& [name, index] : subject_index) index = i++ % folds;
    const int used = std::min<int>(folds, static_cast<int>(subject_index.size()));
    for (std::size_t k = 0; k < labels.size(); ++k) fold[k] = subject_index[who[k]];
    *how = "subject-wise, " + std::to_string(subject_index.size()) + " subjects in " +
           std::to_string(used) + " folds";
    return fold;
  }
  std::vector<int> dealt(classes, 0);
  for (std::size_t k = 0; k < labels.size(); ++k) fold[k] = dealt[labels[k]]++ % folds;
  *how = "stratified " + std::to_string(folds) + "-fold";
  return fold;
}

}  // namespace

DtwSelection selectDtwPreprocessing(const GestureDataset& data,
                                    const std::vector<std::string>& subjects,
                                    const DtwOptions& base, const DtwSelectionOptions& options) {
  if (options.folds < 2) throw std::invalid_argument("DTW selection: folds must be >= 2");
  if (options.max_per_class < 2)
    throw std::invalid_argument("DTW selection: max_per_class must be >= 2");
  if (!subjects.empty() && subjects.size() != data.size())
    throw std::invalid_argument("DTW selection: subjects and samples differ in number");
  const int classes = static_cast<int>(data.class_names.size());

  // A subsample (evenly spaced members of each class, in dataset order, at most per_class of
  // each) and its usable folds' training and held-out sets.
  struct Fold {
    GestureDataset train;
    std::vector<int> held_out;  // indices into Split::picked
  };
  struct Split {
    std::vector<int> picked;  // dataset indices
    std::vector<int> labels;  // per picked
    std::vector<Fold> usable;
    int nonempty = 0;
    int held_out = 0;  // samples held out over the usable folds
    std::string how;
  };
  auto split = [&](int per_class) {
    Split x;
    for (int c = 0; c < classes; ++c) {
      const std::vector<int> members = data.classSamples(c);
      const int n = static_cast<int>(members.size());
      const int keep = std::min(n, per_class);
      for (int i = 0; i < keep; ++i)
        x.picked.push_back(members[static_cast<std::size_t>(i) * n / keep]);
    }
    std::sort(x.picked.begin(), x.picked.end());
    std::vector<std::string> who;
    for (int i : x.picked) {
      x.labels.push_back(data.labels[i]);
      who.push_back(subjects.empty() ? std::string() : subjects[i]);
    }
    const std::vector<int> fold = assignFolds(x.labels, who, classes, options.folds, &x.how);
    for (int f = 0; f < options.folds; ++f) {
      Fold y;
      y.train.feature_name = data.feature_name;
      y.train.dimension = data.dimension;
      y.train.class_names = data.class_names;
      for (std::size_t k = 0; k < x.picked.size(); ++k) {
        if (fold[k] == f)
          y.held_out.push_back(static_cast<int>(k));
        else
          y.train.add(data.samples[x.picked[k]], x.labels[k]);
      }
      if (y.held_out.empty()) continue;
      ++x.nonempty;
      const std::vector<int> counts = y.train.classCounts();
      if (*std::min_element(counts.begin(), counts.end()) < 2) continue;
      x.held_out += static_cast<int>(y.held_out.size());
      x.usable.push_back(std::move(y));
    }
    return x;
  };
  DtwSelection out;
  Split first_split = split(options.max_per_class);
  if (first_split.usable.empty()) return out;

  std::vector<SeriesNormalisation> norms = options.normalisations;
  if (!base.choose_normalisation) norms = {base.normalisation};
  // Candidate lengths in frames as matched, after the smoothing's block averaging: resampled
  // to frames x smoothing_factor first.
  std::vector<int> lengths;
  for (int frames : options.resample_frames) {
    const int length = frames * std::max(1, base.smoothing_factor);
    if (std::find(lengths.begin(), lengths.end(), length) == lengths.end())
      lengths.push_back(length);
  }
  if (!base.choose_resampling) lengths = {base.resample_length};
  std::vector<std::vector<char>> right_of;  // per score, per held-out sample of its split: right
  auto score = [&](const Split& x, DtwTemplateSelection kind, SeriesNormalisation n, int length,
                   double radius) {
    DtwOptions o = base;
    o.choose_normalisation = o.choose_resampling = o.choose_templates = o.choose_radius = false;
    o.normalisation = n;
    o.resample_length = length;
    o.templates = kind;
    o.radius = radius;
    o.null_rejection = false;
    std::vector<char> right;
    for (const Fold& f : x.usable) {
      DtwClassifier dtw(o);
      dtw.train(f.train);
      DtwWorkspace ws;
      for (int k : f.held_out)
        right.push_back(dtw.predict(data.samples[x.picked[k]], &ws).label == x.labels[k] ? 1 : 0);
    }
    const double hits = static_cast<double>(std::count(right.begin(), right.end(), 1));
    out.scores.push_back({n, length, kind, radius, hits / x.held_out, x.held_out});
    right_of.push_back(std::move(right));
  };
  // The standard error of the difference of two scores of one split: both judge the same
  // held-out samples, so what varies is only where they disagree (b samples right only with
  // the one, c only with the other): sqrt(b + c - (b - c)^2 / n) / n (the paired, McNemar
  // form), at least one sample (1 / n). Two candidates that differ on few samples are told
  // apart by fewer than the unpaired sqrt(p (1 - p) / n) would need: on `simulate
  // skeleton-gestures`, 30 matched frames against none scored 0.846 to 0.838 of 1896
  // (paired 0.006, unpaired 0.008), and 87.3 % to 85.2 % on the test part.
  auto pairedSe = [&](int i, int j) {
    const std::vector<char>& a = right_of[i];
    const std::vector<char>& b = right_of[j];
    const double n = static_cast<double>(a.size());
    double only_a = 0.0, only_b = 0.0;
    for (std::size_t k = 0; k < a.size(); ++k) {
      only_a += a[k] && !b[k] ? 1.0 : 0.0;
      only_b += b[k] && !a[k] ? 1.0 : 0.0;
    }
    const double d = only_a - only_b;
    return std::max(std::sqrt(std::max(0.0, only_a + only_b - d * d / n)) / n, 1.0 / n);
  };
  auto bestOf = [&](const std::vector<int>& among) {
    int best = among.front();
    for (int i : among)
      if (out.scores[i].accuracy > out.scores[best].accuracy) best = i;
    return best;
  };
  auto close = [&](int i, int best) {
    return out.scores[i].accuracy >= out.scores[best].accuracy - pairedSe(i, best) * (1.0 + 1e-9);
  };
  // The one-standard-error rule over the candidates `among` (indices into scores of one split,
  // simplest first): the first whose accuracy is within one standard error of the best's
  // (paired, at least one held-out sample), so that one lucky sample does not change the
  // pre-processing.
  auto choose = [&](const std::vector<int>& among) {
    const int best = bestOf(among);
    std::size_t c = 0;
    while (!close(among[c], best)) ++c;
    out.chosen = among[c];
    out.margin = pairedSe(among[c], best);
  };
  auto indices = [&](std::size_t from) {
    std::vector<int> v;
    for (std::size_t i = from; i < out.scores.size(); ++i) v.push_back(static_cast<int>(i));
    return v;
  };

  // Stage 1, the normalisation and length, judged with the medoid templates (or the fixed
  // kind): one template per class cannot pass by a near-copy of the held-out sample, which
  // every-sample templates can when the folds are not subject-wise (a foreign file without
  // subject ids: the same person's other repetitions of the letter, at the same place, are in
  // the training part, and no normalisation at all scores best, then fails on new people).
  // With the templates open, stage 1 judges the normalisation alone, at the first length (as
  // recorded): how fine a length pays depends on the templates (stage 3), and medoid scores
  // misjudge it (on `simulate air-writing` centre_extent medoids resampled to 30 matched
  // frames scored 0.991, above every sample's 0.988, and took the choice, 97.5 % against 99.4 %
  // on the test writers); the lengths are judged with every sample a template.
  const bool staged = base.choose_templates && options.templates.size() > 1;
  const DtwTemplateSelection first = staged ? options.templates.front() : base.templates;
  for (SeriesNormalisation norm : norms)
    for (int length : lengths) {
      score(first_split, first, norm, length, base.radius);
      if (staged) break;
    }
  choose(indices(0));
  const Split* used = &first_split;
  // Stage 2, the templates: the kinds in order, simplest first, each with every pre-processing
  // stage 1 could not tell from its best (within a standard error), in the order tried.
  // One-standard-error picks among medoid scores are close calls: on one seed of
  // `simulate skeleton-gestures` stage 1 took offset_first_frame (0.555) over centre_extent
  // (0.571), which with every sample a template scored 0.682 against 0.79 (81.3 % against
  // 85.4 % on the test part); judged again with the templates, the better one wins.
  Split large;
  if (staged) {
    const int stage1 = out.chosen;
    const std::size_t from = out.scores.size();
    const int best1 = bestOf(indices(0));
    // The normalisations of stage 1's pick and of every score it could not tell from its best,
    // each with every length: how fine a length pays depends on the templates (below), so
    // medoid scores do not decide it.
    std::vector<SeriesNormalisation> near;
    for (SeriesNormalisation norm : norms)
      for (std::size_t i = 0; i < from; ++i)
        if (out.scores[i].normalisation == norm &&
            (static_cast<int>(i) == stage1 || close(static_cast<int>(i), best1)) &&
            std::find(near.begin(), near.end(), norm) == near.end())
          near.push_back(norm);
    for (std::size_t i = 1; i < options.templates.size(); ++i)
      for (SeriesNormalisation norm : near)
        for (int length : lengths)
          score(first_split, options.templates[i], norm, length, base.radius);
    std::vector<int> among = indices(from);
    among.insert(among.begin(), stage1);
    choose(among);
    // Stage 3: every sample a template won, so the fold models' templates are the training
    // part's samples, and a subsample of max_per_class of each class gives them far fewer
    // than the model will have (32 against 140 per class on the skeleton set). How fine a
    // length pays depends on that: with 32 none and 30 matched frames scored 0.791 and 0.793,
    // with 112 0.838 and 0.846. The every-sample candidates are judged again on a subsample
    // of up to max_per_class_templates of each class, and the rule chooses among them there.
    const DtwSelectionScore pick = out.scores[out.chosen];
    if (pick.templates != first && options.max_per_class_templates > options.max_per_class) {
      large = split(options.max_per_class_templates);
      if (!large.usable.empty() && large.held_out > first_split.held_out) {
        // Fixed lengths first: on a tie the length whose cost per query is fixed (every DP
        // frames x frames within the band, whatever the longest recording) and whose equal
        // lengths let the search bound whole lane blocks (dtw_classifier.h) wins.
        std::vector<DtwSelectionScore> again;
        for (int fixed = 1; fixed >= 0; --fixed)
          for (std::size_t i = from; i < out.scores.size(); ++i)
            if ((out.scores[i].resample_length > 0) == (fixed == 1)) again.push_back(out.scores[i]);
        const std::size_t at = out.scores.size();
        for (const DtwSelectionScore& s : again)
          score(large, s.templates, s.normalisation, s.resample_length, s.radius);
        choose(indices(at));
        used = &large;
      }
    }
  }
  // Stage 4, the warping band: the chosen pre-processing with each radius, narrowest first (the
  // most constrained alignment, and the cheapest search), on the split judged last; the rule
  // keeps the narrowest within one standard error of the best. Learned constraints often are
  // narrower than the customary 0.25 and as accurate or more (Ratanamahatana and Keogh 2004);
  // on the skeleton set 0.1 scored within 0.002 of 0.25 at half the search time.
  if (base.choose_radius && !options.radii.empty()) {
    const DtwSelectionScore pick = out.scores[out.chosen];
    std::vector<double> radii = options.radii;
    std::sort(radii.begin(), radii.end());
    std::vector<int> among;
    for (double r : radii) {
      if (r == pick.radius) {
        among.push_back(out.chosen);
        continue;
      }
      score(*used, pick.templates, pick.normalisation, pick.resample_length, r);
      among.push_back(static_cast<int>(out.scores.size()) - 1);
    }
    if (std::find(radii.begin(), radii.end(), pick.radius) == radii.end()) {
      // the pick's own radius in its place by width
      std::size_t at = 0;
      while (at < radii.size() && radii[at] < pick.radius) ++at;
      among.insert(among.begin() + static_cast<std::ptrdiff_t>(at), out.chosen);
    }
    choose(among);
  }
  out.folds = used->how + (static_cast<int>(used->usable.size()) < used->nonempty
                               ? " (" + std::to_string(used->usable.size()) + " usable)"
                               : std::string());
  out.samples = static_cast<int>(used->picked.size());
  return out;
}

}  // namespace sign_hand::core
