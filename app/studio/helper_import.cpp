#include "app/studio/helper_import.h"

#include <atomic>
#include <cassert>
#include <filesystem>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>

#include <QCoreApplication>
#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>

#include "core/motion/io/take_file.h"

namespace styleirl::studio {

namespace {

QString tr(const char* text) { return QCoreApplication::translate("HelperImport", text); }

// The command-line form of the import and normalization options (motion_options.h).
std::vector<std::string> option_args(const ImportOptions& import, const NormalizeOptions& n) {
  assert(n.align_start && n.floor_at_zero);  // the command line has no switch for these
  std::vector<std::string> args = {"--format", "take"};
  if (import.animation != 0)
    args.insert(args.end(), {"--animation", std::to_string(import.animation)});
  if (n.units) args.insert(args.end(), {"--units", unit_name(*n.units)});
  if (n.up_axis) {
    args.insert(args.end(), {"--up", std::string(n.up_negative ? "-" : "+") +
                                         static_cast<char>('x' + *n.up_axis)});
  }
  if (n.root_offset != RootOffsetRule::kDetect) {
    args.insert(args.end(),
                {"--root-offset", n.root_offset == RootOffsetRule::kAdd ? "add" : "ignore"});
  }
  if (!n.drop_leading_tpose) args.push_back("--keep-tpose");
  return args;
}

}  // namespace

import_helper::HelperOptions default_import_options() {
  import_helper::HelperOptions o;
  QString program = qEnvironmentVariable("STYLEIRL_CLI");
  if (program.isEmpty()) {
    // Beside this program; without a QCoreApplication (the library's plain tests) Qt cannot
    // say where that is, so ask the kernel.
    const QString self = QFileInfo(QStringLiteral("/proc/self/exe")).canonicalFilePath();
    const QString dir = QCoreApplication::instance() ? QCoreApplication::applicationDirPath()
                                                     : QFileInfo(self).absolutePath();
    program = QDir(dir).filePath(QStringLiteral("styleirl"));
  }
  o.command = {program.toStdString()};
  return o;
}

QString importer_problem(const import_helper::HelperOptions& options) {
  if (options.command.empty()) return tr("no motion importer is set");
  const QFileInfo program(QString::fromStdString(options.command.front()));
  if (program.isFile() && program.isExecutable()) return {};
  return tr("the motion importer %1 is missing; the studio imports motion files through the "
            "styleirl program (set STYLEIRL_CLI to its path)")
      .arg(program.filePath());
}

namespace {

// One file through the helper into take_path, and the take read back.
Result<Motion> import_one(const std::string& file, const std::string& take_path,
                          const import_helper::HelperOptions& o, NormalizeReport& report) {
  const import_helper::HelperResult r = import_helper::import_in_helper(file, take_path, o);
  if (!r.ok) return Error{r.error};
  Result<TakeFile> take = load_take(take_path);
  std::error_code ignored;
  std::filesystem::remove(take_path, ignored);
  if (!take) return Error{file + ": the importer's result cannot be read: " + take.error()};
  report = take->report;
  take->motion.source = file;
  return std::move(take->motion);
}

struct Imported {
  std::optional<Result<Motion>> motion;
  NormalizeReport report;
};

}  // namespace

LibraryOptions through_helper(LibraryOptions options, const import_helper::HelperOptions& helper,
                              const std::vector<std::string>& files, ImportProgress progress) {
  QTemporaryDir temp;
  import_helper::HelperOptions o = helper;
  const std::vector<std::string> args = option_args(options.import, options.normalize);
  o.extra_args.insert(o.extra_args.end(), args.begin(), args.end());
  auto take_path = [&temp](size_t k) {
    return temp.filePath(QStringLiteral("%1.take").arg(k)).toStdString();
  };
  // Every file first, kHelpers children at a time (each mostly waits on its own process).
  auto imported = std::make_shared<std::map<std::string, Imported>>();
  for (const std::string& f : files) (*imported)[f];
  std::mutex mutex;
  std::atomic<size_t> next{0};
  int done = 0;
  auto run = [&] {
    for (size_t k = next++; k < files.size(); k = next++) {
      if (progress) {
        const std::lock_guard lock(mutex);
        progress(done, static_cast<int>(files.size()), files[k]);
      }
      NormalizeReport report;
      Result<Motion> m = temp.isValid() ? import_one(files[k], take_path(k), o, report)
                                        : Result<Motion>(Error{files[k] +
                                                               ": no temporary folder for the "
                                                               "importer: " +
                                                               temp.errorString().toStdString()});
      const std::lock_guard lock(mutex);
      Imported& slot = imported->at(files[k]);
      slot.motion.emplace(std::move(m));
      slot.report = report;
      ++done;
    }
  };
  constexpr int kHelpers = 2;
  std::vector<std::thread> threads;
  for (int t = 1; t < kHelpers && files.size() > 1; ++t) threads.emplace_back(run);
  run();
  for (std::thread& t : threads) t.join();

  options.load = [imported, o](const std::string& file, NormalizeReport& report) -> Result<Motion> {
    if (auto it = imported->find(file); it != imported->end() && it->second.motion) {
      report = it->second.report;
      Result<Motion> m = std::move(*it->second.motion);
      it->second.motion.reset();
      return m;
    }
    QTemporaryDir one;  // a file not imported above
    if (!one.isValid()) return Error{file + ": no temporary folder for the importer"};
    return import_one(file, one.filePath(QStringLiteral("take")).toStdString(), o, report);
  };
  return options;
}

Result<ClipLibrary> load_clip_library(const std::string& path,
                                      const import_helper::HelperOptions& helper) {
  Result<std::vector<std::string>> files = collect_motion_files({path});
  if (!files) return Error{files.error()};
  if (files->empty()) return Error{"no motion files (.bvh, .fbx, .gltf, .glb) found"};
  if (const QString problem = importer_problem(helper); !problem.isEmpty()) {
    return Error{problem.toStdString()};
  }
  LibraryOptions options;
  options.keep_motions = true;
  MotionLibrary lib = build_library(*files, through_helper(options, helper, *files));
  if (lib.clips.empty()) {
    return Error{"none of the " + std::to_string(files->size()) +
                 " motion files could be used; the first: " + lib.errors.front()};
  }
  Result<MotionGraph> graph = build_motion_graph(lib.poses);
  if (!graph) return Error{graph.error()};
  return ClipLibrary::make(std::move(lib), *graph);
}

}  // namespace styleirl::studio
