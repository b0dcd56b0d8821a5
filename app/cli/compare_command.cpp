// `styleirl compare`: the three learners on one problem, side by side: a table of results and
// the per-iteration best distance of each (the paper's Figure 5: AL's single policies stall at
// a mixed solution while Convex AL goes on to the closest deterministic policy).

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>

#include "app/cli/cli.h"
#include "app/cli/json_output.h"
#include "app/cli/learn_inputs.h"
#include "app/cli/output_checks.h"
#include "core/learn/make_learner.h"

namespace styleirl::cli {

namespace {

std::string fixed(double x, int width, int precision) {
  char buf[64];
  if (std::isnan(x)) {
    std::snprintf(buf, sizeof buf, "%*s", width, "-");
  } else {
    std::snprintf(buf, sizeof buf, "%*.*g", width, precision, x);
  }
  return buf;
}

}  // namespace

Status run_compare(const std::vector<std::string>& args, std::ostream& out) {
  std::set<std::string> valued = kLearnValued;
  valued.insert("out");
  Result<Options> o = Options::parse(args, valued);
  if (!o) return Error{o.error()};
  Result<std::optional<std::string>> out_path = o->single("out");
  if (!out_path) return Error{out_path.error()};
  if (out_path->has_value()) {
    std::vector<std::string> inputs = o->all("mdp");
    for (const std::string& d : o->all("demos")) inputs.push_back(d);
    if (Status s = refuse_output_onto_inputs(**out_path, inputs); !s) return s;
  }
  Result<LearnInputs> in = read_learn_inputs(*o);
  if (!in) return Error{in.error()};

  std::vector<std::unique_ptr<Learner>> learners;
  for (Algorithm a : kAllAlgorithms) {
    Result<std::unique_ptr<Learner>> l = make_learner(a, *in->problem, in->options);
    if (!l) return Error{l.error()};
    while ((*l)->step()) {
    }
    if ((*l)->stop_reason() == StopReason::kFailed) {
      return Error{std::string((*l)->name()) + " failed: " + (*l)->error()};
    }
    learners.push_back(std::move(*l));
  }

  out << "learner     iterations  best distance  mixture distance   seconds  stop\n";
  for (const auto& l : learners) {
    const LearnerResult r = l->result();
    char line[200];
    std::snprintf(line, sizeof line, "%-10s  %10d  %13s  %16s  %8.3f  %s\n",
                  std::string(l->name()).c_str(), r.iterations, fixed(r.distance, 13, 6).c_str(),
                  fixed(r.mixture_distance, 16, 6).c_str(), r.seconds,
                  std::string(to_string(r.stop)).c_str());
    out << line;
  }
  const double convex = learners[0]->result().distance;
  for (size_t i = 1; i < learners.size(); ++i) {
    const double other = learners[i]->result().distance;
    out << "  " << learners[i]->name() << "'s closest policy is ";
    if (convex > 0.0) {
      out << fixed(other / convex, 0, 3) << " times as far from mu_E as Convex AL's\n";
    } else {
      out << "at " << fixed(other, 0, 6) << " (Convex AL's is at 0)\n";
    }
  }

  out << "\nbest distance by iteration (Figure 5)\niteration";
  size_t rows = 0;
  for (const auto& l : learners) {
    char head[32];
    std::snprintf(head, sizeof head, "  %12s", std::string(l->name()).c_str());
    out << head;
    rows = std::max(rows, l->history().size());
  }
  out << "\n";
  for (size_t i = 0; i < rows; ++i) {
    char cell[32];
    std::snprintf(cell, sizeof cell, "%9zu", i + 1);
    out << cell;
    for (const auto& l : learners) {
      // A learner that stopped keeps its last best distance.
      const auto& h = l->history();
      const double d = h.empty() ? std::nan("") : h[std::min(i, h.size() - 1)].best_distance;
      out << "  " << fixed(d, 12, 6);
    }
    out << "\n";
  }

  if (out_path->has_value()) {
    std::ofstream file(**out_path);
    if (!file) return Error{"cannot write " + **out_path};
    file << "{\"learners\": [\n";
    for (size_t i = 0; i < learners.size(); ++i) {
      if (i) file << ",\n";
      write_learner_json(file, *learners[i]);
    }
    file << "]}\n";
    file.close();
    if (!file) return Error{"writing " + **out_path + " failed"};
  }
  return {};
}

}  // namespace styleirl::cli
