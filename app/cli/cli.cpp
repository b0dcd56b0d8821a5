#include "app/cli/cli.h"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <functional>

#include "app/cli/options.h"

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
       "solve --mdp FILE --weights W1,W2,... [--priority F1,F2,...] [--tie-tolerance T] "
       "[--out FILE]",
       "optimal deterministic policy and exact values: {\"policy\", \"values\", \"seconds\"}",
       run_solve},
      {{"mu"},
       "mu --mdp FILE (--weights W1,... [--priority F1,...] [--tie-tolerance T] | --demos FILE)",
       "feature expectations averaged over start states (policy) or trajectories (demos)",
       run_mu},
      {{"blend"},
       "blend --mdp FILE --style W1,... --style W1,... [...] [--mix C1,C2,...] "
       "[--priority F1,...] [--tie-tolerance T]",
       "solve a blend of learned styles (Figure 1f): {\"weights\", \"mu\", \"policy\", ...}",
       run_blend},
      {{"convert"},
       "convert --mdp FILE --out FILE [--to binary|json]",
       "rewrite an MDP in the binary format (loads in a fraction of the JSON's time) or as JSON",
       run_convert},
      {{"bench", "solve"},
       "bench solve --states N --actions A --features K [--seed S] [--gamma G] "
       "[--cancel-after S]",
       "cold solve, warm re-solve, memory bound and peak memory on a random MDP (one JSON line)",
       run_bench_solve},
      {{"bench", "load"},
       "bench load --states N --actions A --features K [--seed S] [--dir DIR]",
       "load time of a random MDP as JSON and as binary, against its cold solve (one JSON line)",
       run_bench_load},
      // Learners.
      {{"learn"},
       "learn (--mdp FILE --demos FILE [...] | --environment FILE... --examples FILE...) "
       "[--algo convex|projection|maxmargin|auto] [--max-iter N] [--patience N] [--time-budget S] "
       "[--target D] [--horizon infinite|example] [--initial W1,...] [--priority F1,...] "
       "[--tie-tolerance T] [--max-facets N] [--out FILE]",
       "learn reward weights from examples: {\"algo\", \"weights\", \"mu\", \"distance\", "
       "\"history\", ...}",
       run_learn},
      {{"compare"},
       "compare --mdp FILE --demos FILE [...] [--max-iter N] [--patience N] [--priority F1,...] "
       "[--tie-tolerance T] [--out FILE]",
       "Convex AL, projection and max-margin AL on one problem: table and best-distance curves",
       run_compare},
      {{"bench", "learn"},
       "bench learn --states N --actions A --features K [--seed S] [--gamma G] [--max-iter N] "
       "[--patience N] [--learners L1,...] [--expert walk|styled] [--quantize Q] [--max-facets N] "
       "[--time-budget S] [--refine]",
       "each learner on a random MDP with a random-walk (or styled) expert (one JSON line per "
       "learner)",
       run_bench_learn},
      {{"bench", "grid"},
       "bench grid [--seed S] [--expert noisy|walker|mixed] [--max-iter N] [--no-exhaustive]",
       "Convex AL's certified stop against exhaustive enumeration on a 12 x 12 region grid "
       "(one JSON line)",
       run_bench_grid},
      {{"motion", "info"},
       "motion info FILE... [--units U] [--up AXIS] [--keep-tpose] ...",
       "per file, one JSON line: joints, frames, fps, seconds, units, scale, root travel, speed",
       run_motion_info},
      {{"motion", "graph"},
       "motion graph FILES_OR_DIRS... [--out FILE] [--threshold M] [--no-segment] [--mirror] ...",
       "cut into step clips, build the motion graph: {\"clips\", \"edges\", \"components\", ...}",
       run_motion_graph},
      {{"motion", "starter"},
       "motion starter [--out DIR]",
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
      {{"motion", "import"},
       "motion import FILE --out FILE [--format bvh|take] [--units U] [--up AXIS] ...",
       "one file imported (content checked first), normalized, written as BVH or as a lossless "
       "take file: the studio's helper process",
       run_motion_import},
      // Scenarios.
      {{"scenario", "list"},
       "scenario list [--assets DIR]",
       "one JSON line per shipped environment: {\"scenario\", \"environment\", \"file\"}",
       run_scenario_list},
      {{"scenario", "build"},
       "scenario build --environment FILE [--motions DIR...] [--out mdp.json]",
       "build a scenario's MDP: {\"states\", \"states_bound\", \"actions\", \"features\", "
       "\"seconds\", ...}; --out writes it as styleirl-mdp/1",
       run_scenario_build},
      {{"scenario", "play"},
       "scenario play --environment FILE (--weights W1,... | --style-file FILE) [--start I] "
       "[--steps N] [--motions DIR...] --out take.bvh",
       "roll the style's controller out and write the motion as BVH, the path as JSON",
       run_scenario_play},
      {{"scenario", "examples"},
       "scenario examples [--out DIR] [--scenario navigation|map|bombardment] [--max-iter N] "
       "[--patience N] "
       "[--no-learn]",
       "remake the bundled styles' examples with their scripted controllers and learn their "
       "weights (default: assets/styles/)",
       run_scenario_examples},
      {{"scenario", "evaluate"},
       "scenario evaluate [--scenario navigation|map|bombardment|floor] [--shipped] "
       "[--environment FILE...] [--styles DIR] [--steps N] [--max-iter N] [--patience N]",
       "each bundled style (learned from its examples, or shipped with --shipped) on every "
       "environment it applies to: one JSON line of signature statistics each",
       run_scenario_evaluate},
      // Projects and exports.
      {{"project", "info"},
       "project info FILE.styleirl",
       "the project's environments, examples (steps, whether each replays) and styles (one "
       "JSON line)",
       run_project_info},
      {{"project", "check"},
       "project check FILE.styleirl",
       "validate a project: every environment builds, every example replays, every style fits "
       "its scenario (exit 1 naming the first item that does not)",
       run_project_check},
      {{"export", "weights"},
       "export weights --project FILE --style NAME [--environment NAME] --out FILE.json",
       "a style's reward weights with the features' names and formulas, priority, gamma and "
       "what it was learned from (styleirl-style-weights/1)",
       run_export_weights},
      {{"export", "controller"},
       "export controller --project FILE --style NAME [--environment NAME] --out FILE.json",
       "the style's policy in an environment with its state encoding, clips and environment, "
       "for a game to run without the learner (styleirl-controller/1)",
       run_export_controller},
      {{"export", "motion"},
       "export motion --project FILE --style NAME [--environment NAME] [--start I] [--steps N] "
       "--out FILE.bvh|.gltf|.glb",
       "the style's controller rolled out and baked into one take, written as BVH or glTF",
       run_export_motion},
      {{"controller", "run"},
       "controller run --controller FILE [--start I] [--steps N]",
       "follow an exported controller from a start using the file alone: clips and path (one "
       "JSON line)",
       run_controller_run},
      {{"bench", "blend"},
       "bench blend --environment FILE [--styles FILE,FILE,...] [--motions DIR...] [--sweep N] "
       "[--cold]",
       "warm re-solves of a blend over a sweep of slider values on a scenario's MDP: "
       "resolve_seconds_p50 and _max (one JSON line)",
       run_bench_blend},
  };
  return list;
}

// For `styleirl motion` or `styleirl motion frob`: names the missing or unknown subcommand
// of a two-word command, or returns false when args[0] starts none.
bool explain_subcommand(const std::vector<std::string>& args, std::ostream& err) {
  std::string known;
  for (const Command& c : commands()) {
    if (c.words.size() == 2 && c.words[0] == args[0])
      known += (known.empty() ? "" : ", ") + c.words[1];
  }
  if (known.empty()) return false;
  if (args.size() < 2 || args[1].rfind("--", 0) == 0) {
    err << "styleirl " << args[0] << ": name a subcommand (" << known << ")\n";
  } else {
    err << "styleirl " << args[0] << ": unknown subcommand '" << args[1] << "' (" << known << ")\n";
  }
  return true;
}

// Runs one command; the exit code as run() documents it.
int run_command(const Command& c, const std::vector<std::string>& rest, std::ostream& out,
                std::ostream& err) {
  std::string name;
  for (const std::string& w : c.words) name += (name.empty() ? "" : " ") + w;
  try {
    if (Status s = c.run(rest, out); !s) {
      err << "styleirl " << name << ": " << without_usage_mark(s.error()) << "\n";
      return is_usage_error(s.error()) ? 2 : 1;
    }
  } catch (const std::bad_alloc&) {
    err << "styleirl " << name << ": out of memory\n";
    return 1;
  } catch (const std::exception& e) {  // a bug, but still one line and no abort
    err << "styleirl " << name << ": internal error: " << e.what() << "\n";
    return 1;
  }
  errno = 0;
  if (!out.flush()) {  // a full disk, a closed pipe: the output the command promised is lost
    err << "styleirl " << name << ": writing the output failed"
        << (errno ? std::string(": ") + std::strerror(errno) : std::string()) << "\n";
    return 1;
  }
  return 0;
}

void print_help(std::ostream& out) {
  out << "styleirl: learn behaviour styles with inverse reinforcement learning\n"
         "(Lee & Popovic, SIGGRAPH 2010). File formats: docs/formats.md.\n\n"
         "usage:\n";
  for (const Command& c : commands()) {
    out << "  styleirl " << c.usage << "\n      " << c.summary << "\n";
  }
  out << "\n  --priority F1,F2,...   ties between optimal policies go to the largest feature\n"
         "                         expectations in this order (feature names or 0-based\n"
         "                         indices; unlisted features follow in index order)\n"
         "  --tie-tolerance T      relative tolerance under which Q-values tie (default 1e-9)\n";
  out << "\n  styleirl COMMAND --help   shows a command's usage (styleirl motion --help: the "
         "motion commands)\n"
         "  styleirl --version        prints the version\n"
         "exit status: 0 success; 1 the command failed after reading files or computing,\n"
         "  writing its output included (one line on stderr says why); 2 bad usage, found from\n"
         "  the arguments alone: an unknown command, subcommand or option, a missing or repeated\n"
         "  option or value, a value out of range (one line on stderr says which)\n";
}

}  // namespace

int run(const std::vector<std::string>& args, std::ostream& out, std::ostream& err) {
  if (args.size() == 1 && args[0] == "--version") {
    out << "styleirl " << STYLEIRL_VERSION << "\n";
    return 0;
  }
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
    return run_command(c, rest, out, err);
  }
  if (args.size() == 2 && (args[1] == "--help" || args[1] == "-h")) {
    bool any = false;
    for (const Command& c : commands()) {
      if (c.words.size() == 2 && c.words[0] == args[0]) {
        out << (any ? "" : "usage:\n") << "  styleirl " << c.usage << "\n      " << c.summary
            << "\n";
        any = true;
      }
    }
    if (any) return 0;
  }
  if (explain_subcommand(args, err)) return 2;
  err << "styleirl: unknown command '" << args[0] << "' (see styleirl --help)\n";
  return 2;
}

}  // namespace styleirl::cli
