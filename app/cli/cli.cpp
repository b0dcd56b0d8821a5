#include "app/cli/cli.h"

#include <algorithm>
#include <functional>

namespace styleirl::cli {

namespace {

struct Command {
  std::vector<std::string> words;
  std::string usage;
  std::string summary;
  std::function<Status(const std::vector<std::string>&, std::ostream&)> run;
};

const std::vector<Command>& commands() {
  static const std::vector<Command> list = {
      {{"demo"},
       "demo [--assets DIR]",
       "learn the style of the bundled grid-world example and show the learned policy",
       run_demo},
      {{"example"},
       "example [--assets DIR] [--out DIR]",
       "regenerate assets/examples/gridworld.{mdp,demos}.json from gridworld.map",
       run_example},
      {{"solve"},
       "solve --mdp FILE --weights W1,W2,... [--priority F1,F2,...] [--out FILE]",
       "optimal deterministic policy and exact values: {\"policy\", \"values\", \"seconds\"}",
       run_solve},
      {{"mu"},
       "mu --mdp FILE (--weights W1,... | --demos FILE)",
       "feature expectations averaged over start states (policy) or trajectories (demos)",
       run_mu},
      {{"blend"},
       "blend --mdp FILE --style W1,... --style W1,... [...] [--mix C1,C2,...]",
       "solve a blend of learned styles (Figure 1f): {\"weights\", \"mu\", \"policy\", ...}",
       run_blend},
      {{"bench", "solve"},
       "bench solve --states N --actions A --features K [--seed S] [--gamma G]",
       "cold solve, warm re-solve, memory bound and peak memory on a random MDP (one JSON line)",
       run_bench_solve},
      // Learners.
      {{"learn"},
       "learn --mdp FILE --demos FILE [--mdp FILE --demos FILE ...] "
       "[--algo convex|projection|maxmargin] [--max-iter N] [--patience N] [--time-budget S] "
       "[--target D] [--horizon infinite|example] [--initial W1,...] [--out FILE]",
       "learn reward weights from examples: {\"algo\", \"weights\", \"mu\", \"distance\", "
       "\"history\", ...}",
       run_learn},
      {{"compare"},
       "compare --mdp FILE --demos FILE [...] [--max-iter N] [--patience N] [--out FILE]",
       "Convex AL, projection and max-margin AL on one problem: table and best-distance curves",
       run_compare},
      {{"bench", "learn"},
       "bench learn --states N --actions A --features K [--seed S] [--gamma G] [--max-iter N] "
       "[--patience N] [--learners L1,...] [--expert walk|styled] [--refine]",
       "each learner on a random MDP with a random-walk (or styled) expert (one JSON line per "
       "learner)",
       run_bench_learn},
      {{"motion", "info"},
       "motion info FILE... [--units U] [--up AXIS] [--keep-tpose] ...",
       "per file, one JSON line: joints, frames, fps, seconds, units, scale, root travel, speed",
       run_motion_info},
      {{"motion", "graph"},
       "motion graph FILES_OR_DIRS... [--out FILE] [--threshold M] [--no-segment] [--mirror] ...",
       "cut into step clips, build the motion graph: {\"clips\", \"edges\", \"components\", ...}",
       run_motion_graph},
      {{"motion", "starter"},
       "motion starter [--out DIR] [--figures]",
       "write the bundled procedural clip library (default: assets/motions/)",
       run_motion_starter},
      {{"motion", "bench"},
       "motion bench [--clips N] [--fps F] [--keep DIR]",
       "time import, segmentation and the motion graph on N generated BVH clips (one JSON line)",
       run_motion_bench},
      {{"motion", "play"},
       "motion play FILES_OR_DIRS... --path I,J,... [--out FILE.bvh] [--blend S] [--no-cleanup] "
       "[--mirror]",
       "clips played as one take, transitions blended and feet planted; --out writes it as BVH",
       run_motion_play},
      {{"motion", "gait"},
       "motion gait FILE... [--sketch FILE.png] [--first F] [--step N] [--count N] ...",
       "per file, one JSON line of gait figures (knee, pelvis, feet, speeds); --sketch draws "
       "stick figures of the first file",
       run_motion_gait},
  };
  return list;
}

void print_help(std::ostream& out) {
  out << "styleirl: learn behaviour styles with inverse reinforcement learning\n"
         "(Lee & Popovic, SIGGRAPH 2010). File formats: docs/formats.md.\n\n"
         "usage:\n";
  for (const Command& c : commands()) {
    out << "  styleirl " << c.usage << "\n      " << c.summary << "\n";
  }
  out << "\n  styleirl COMMAND --help   shows a command's usage\n"
         "exit status: 0 success, 1 the command failed (one line on stderr says why), 2 bad "
         "usage\n";
}

}  // namespace

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    print_help(args.empty() ? err : out);
    return args.empty() ? 2 : 0;
  }
  for (const Command& c : commands()) {
    if (args.size() < c.words.size() || !std::equal(c.words.begin(), c.words.end(), args.begin())) {
      continue;
    }
    const std::vector<std::string> rest(args.begin() + static_cast<long>(c.words.size()),
                                        args.end());
    if (std::find(rest.begin(), rest.end(), "--help") != rest.end()) {
      out << "usage: styleirl " << c.usage << "\n  " << c.summary << "\n";
      return 0;
    }
    std::string name;
    for (const std::string& w : c.words) name += (name.empty() ? "" : " ") + w;
    try {
      if (Status s = c.run(rest, out); !s) {
        err << "styleirl " << name << ": " << s.error() << "\n";
        return 1;
      }
    } catch (const std::bad_alloc&) {
      err << "styleirl " << name << ": out of memory\n";
      return 1;
    } catch (const std::exception& e) {  // a bug, but still one line and no abort
      err << "styleirl " << name << ": internal error: " << e.what() << "\n";
      return 1;
    }
    return 0;
  }
  err << "styleirl: unknown command '" << args[0] << "' (see styleirl --help)\n";
  return 2;
}

}  // namespace styleirl::cli
