// The learn worker as the studio uses it: learning runs on the worker's thread (asserted by
// thread identity in every report and in the outcome), one report per iteration, cancel stops
// with the best result so far, missing examples or features are explained, the project's
// entries are built on the worker, and a warm re-learn after one more example needs fewer
// solves than learning from scratch.

#include <QSignalSpy>
#include <QTest>
#include <QThread>

#include "app/studio/learn_controller.h"
#include "tests/studio/gui_test_util.h"
#include "tests/studio/learn_test_util.h"

using namespace styleirl;
using namespace styleirl::studio;
using namespace styleirl::studio::testing;

class LearnWorkerTest : public QObject {
  Q_OBJECT

  std::shared_ptr<const ScenarioMdp> map_;

  std::shared_ptr<const ScenarioMdp> small_map() {
    if (!map_) {
      auto lib = styleirl::testing::starter_clips();
      if (!lib) return nullptr;
      Result<std::shared_ptr<const ScenarioMdp>> m =
          build_scenario(styleirl::testing::small_map(), lib);
      if (m) map_ = *m;
    }
    return map_;
  }

  LearnRequest request(int examples, Algorithm algorithm = Algorithm::kConvex) {
    LearnRequest r;
    r.sets.push_back({small_map(), scripted_examples(*small_map(), examples)});
    for (const std::string& f : small_map()->mdp().feature_names()) r.features.push_back(f);
    r.algorithm = algorithm;
    r.max_iterations = 60;
    r.patience = 10;
    r.label = QStringLiteral("test");
    return r;
  }

  // Learns and waits; the outcome, with the reports in *reports.
  static LearnOutcome run(LearnController& c, const LearnRequest& r,
                          QVector<LearnProgress>* reports = nullptr) {
    QVector<LearnProgress> got;
    auto conn = QObject::connect(&c, &LearnController::progress,
                                 [&](const LearnProgress& p) { got.push_back(p); });
    QSignalSpy done(&c, &LearnController::finished);
    c.learn(r);
    const bool ok = done.wait(120000);
    QObject::disconnect(conn);
    if (reports) *reports = got;
    return ok ? done.takeFirst().at(0).value<LearnOutcome>() : LearnOutcome{};
  }

 private slots:
  void learnsOnTheWorkerThread() {
    QVERIFY(small_map());
    LearnController c;
    QVector<LearnProgress> reports;
    const LearnOutcome o = run(c, request(2), &reports);
    QVERIFY2(o.ok, qPrintable(o.message));
    const auto ui = reinterpret_cast<quintptr>(QThread::currentThread());
    const auto worker = reinterpret_cast<quintptr>(c.worker_thread());
    QVERIFY(worker != ui);
    QCOMPARE(o.thread, worker);
    QCOMPARE(reports.size(), o.iterations);
    double best = std::numeric_limits<double>::infinity();
    int solves = 0;
    for (int i = 0; i < reports.size(); ++i) {
      QCOMPARE(reports[i].thread, worker);
      QCOMPARE(reports[i].iteration, i + 1);
      QVERIFY(reports[i].best_distance <= best);
      QVERIFY(reports[i].solves > solves);  // every iteration solves at least once
      best = reports[i].best_distance;
      solves = reports[i].solves;
    }
    QCOMPARE(o.distance, best);
    QCOMPARE(o.solves, solves);
    QCOMPARE(static_cast<int>(o.weights.size()), 8);
    QCOMPARE(o.scenario_features.size(), 8);
    QVERIFY(o.certified ==
            (o.stop == QLatin1String("certified") || o.stop == QLatin1String("converged")));
    QCOMPARE(o.examples, (QStringList{"normal 0", "normal 1"}));
    QCOMPARE(o.environments, QStringList{"small_map"});
  }

  void missingExamplesOrFeaturesAreExplained() {
    QVERIFY(small_map());
    LearnController c;
    LearnRequest none = request(2);
    none.sets.front().examples.clear();
    LearnOutcome o = run(c, none);
    QVERIFY(!o.ok);
    QVERIFY2(o.message.contains(QLatin1String("no examples")), qPrintable(o.message));
    LearnRequest no_features = request(2);
    no_features.features.clear();
    o = run(c, no_features);
    QVERIFY(!o.ok);
    QVERIFY2(o.message.startsWith(QLatin1String("No features are selected")),
             qPrintable(o.message));
    LearnRequest unknown = request(2);
    unknown.features = {"moving_s", "speed_of_light"};
    o = run(c, unknown);
    QCOMPARE(o.message, QStringLiteral("The scenario has no feature \"speed_of_light\"."));
  }

  void learnsFromASubsetOfFeatures() {
    QVERIFY(small_map());
    LearnController c;
    LearnRequest r = request(2);
    r.features = {"moving_s", "in_goal", "sidestep", "near_0.5m"};
    r.priority = {"in_goal", "moving_s"};
    const LearnOutcome o = run(c, r);
    QVERIFY2(o.ok, qPrintable(o.message));
    QCOMPARE(o.learned_features, (QStringList{"moving_s", "in_goal", "sidestep", "near_0.5m"}));
    for (int k = 0; k < o.scenario_features.size(); ++k) {
      if (!o.learned_features.contains(o.scenario_features[k])) QCOMPARE(o.weights[k], 0.0);
    }
    double norm = 0;
    for (double w : o.weights) norm += w * w;
    QVERIFY(std::abs(norm - 1.0) < 1e-9);  // the learner's unit w, spread over all features
  }

  void cancelKeepsTheBestSoFar() {
    QVERIFY(small_map());
    LearnController c;
    LearnRequest r = request(3, Algorithm::kProjection);
    r.max_iterations = 100000;  // only the cancel ends it
    r.patience = 0;
    QVector<LearnProgress> got;
    connect(&c, &LearnController::progress, this, [&](const LearnProgress& p) {
      got.push_back(p);
      if (got.size() == 5) c.cancel();
    });
    QSignalSpy done(&c, &LearnController::finished);
    c.learn(r);
    QVERIFY(done.wait(120000));
    const LearnOutcome o = done.takeFirst().at(0).value<LearnOutcome>();
    QVERIFY(o.ok);
    QVERIFY(o.cancelled);
    QCOMPARE(o.stop, QStringLiteral("cancelled"));
    QVERIFY(o.iterations >= 5 && o.iterations < 100000);
    QCOMPARE(o.iterations, got.size());
    QCOMPARE(o.distance, got.back().best_distance);
    QVERIFY(c.last_cancel_latency_ms() >= 0);
    qInfo("cancel answered after %.3f ms, %d iterations", c.last_cancel_latency_ms(), o.iterations);
  }

  void buildsTheProjectsEntriesOnTheWorker() {
    QVERIFY(small_map());
    LearnController c;
    ProjectLearnJob job;
    job.motion_library = QString::fromStdString(assets_dir() + "/motions");
    job.environments = {environment_item(styleirl::testing::small_map())};
    for (const ScenarioExample& e : scripted_examples(*small_map(), 4)) {
      job.examples.push_back(example_item(e));
    }
    job.scenario = QStringLiteral("map");
    job.request = request(1);
    job.request.sets.clear();
    QSignalSpy building(&c, &LearnController::building);
    QSignalSpy done(&c, &LearnController::finished);
    c.learn(job);
    QVERIFY(done.wait(120000));
    const LearnOutcome o = done.takeFirst().at(0).value<LearnOutcome>();
    QVERIFY2(o.ok, qPrintable(o.message));
    QCOMPARE(o.examples.size(), 4);
    QCOMPARE(o.thread, reinterpret_cast<quintptr>(c.worker_thread()));
    QVERIFY(building.size() >= 1);
    // An example that names no environment of the project's map scenario is left out; one
    // whose clips no longer replay stops learning with its name.
    ProjectItem broken = job.examples.front();
    broken.name = QStringLiteral("broken");
    QJsonObject j = broken.json;
    j.insert(QStringLiteral("name"), broken.name);
    j.insert(QStringLiteral("clips"), QJsonArray{"no_such_clip:0"});
    broken.json = j;
    job.examples.push_back(broken);
    c.learn(job);
    QVERIFY(done.wait(120000));
    const LearnOutcome bad = done.takeFirst().at(0).value<LearnOutcome>();
    QVERIFY(!bad.ok);
    QVERIFY2(bad.message.startsWith(QLatin1String("Example \"broken\" no longer replays in "
                                                  "small_map")),
             qPrintable(bad.message));
  }

  void warmRelearnNeedsFewerSolves() {
    QVERIFY(small_map());
    LearnController warm;
    LearnRequest first = request(3);
    const LearnOutcome a = run(warm, first);
    QVERIFY2(a.ok, qPrintable(a.message));
    QVERIFY(!a.warm);
    LearnRequest more = request(4);  // the same three and one more
    const LearnOutcome w = run(warm, more);
    QVERIFY2(w.ok, qPrintable(w.message));
    QVERIFY(w.warm);
    QCOMPARE(w.curve, QStringLiteral("test (warm)"));
    QCOMPARE(w.kept_policies, a.iterations);  // every iteration found one policy
    LearnController cold;
    const LearnOutcome s = run(cold, more);
    QVERIFY2(s.ok, qPrintable(s.message));
    QVERIFY(!s.warm);
    qInfo(
        "from scratch: %d solves, %d iterations, distance %.4f; warm: %d solves, %d "
        "iterations, distance %.4f",
        s.solves, s.iterations, s.distance, w.solves, w.iterations, w.distance);
    QVERIFY(w.solves < s.solves);
    // A request that changes the features learns from scratch.
    LearnRequest fewer = request(4);
    fewer.features.pop_back();
    const LearnOutcome f = run(warm, fewer);
    QVERIFY(f.ok);
    QVERIFY(!f.warm);
  }
};

int main(int argc, char** argv) { return run_gui_test<LearnWorkerTest>(argc, argv); }

#include "learn_worker_test.moc"
