#include "app/studio/example_items.h"

#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>

namespace styleirl::studio {

ProjectItem example_item(const ScenarioExample& example) {
  ExampleSet set;
  set.examples.push_back(example);
  const QJsonDocument doc =
      QJsonDocument::fromJson(QByteArray::fromStdString(examples_to_json(set)));
  const QJsonObject json = doc.object().value(QLatin1String("examples")).toArray().at(0).toObject();
  return ProjectItem{QString::fromStdString(example.name), json};
}

std::optional<ScenarioExample> item_example(const ProjectItem& item, QString* error) {
  QJsonObject set;
  set.insert(QLatin1String("format"), QLatin1String(kExamplesFormat));
  set.insert(QLatin1String("examples"), QJsonArray{item.json});
  const std::string text = QJsonDocument(set).toJson(QJsonDocument::Compact).toStdString();
  Result<ExampleSet> parsed = parse_examples(text, "example '" + item.name.toStdString() + "'");
  if (!parsed || parsed->examples.size() != 1) {
    if (error) *error = QString::fromStdString(parsed ? "not one example" : parsed.error());
    return std::nullopt;
  }
  return parsed->examples.front();
}

}  // namespace styleirl::studio
