#include "app/gui/targets_file.h"

#include <QCoreApplication>
#include <QFile>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QSaveFile>
#include <array>
#include <cmath>
#include <stdexcept>

namespace stria::gui {
namespace {

// Messages of these free functions, translated in the TargetsFile context.
struct Tr {
  Q_DECLARE_TR_FUNCTIONS(stria::gui::TargetsFile)
};

QString fileName(const std::filesystem::path& path) {
  return QString::fromStdString(path.string());
}

[[noreturn]] void fail(const std::filesystem::path& path, const QString& what) {
  throw std::runtime_error(Tr::tr("targets file '%1': %2").arg(fileName(path), what).toStdString());
}

// The value at `key` of `object`, which must exist and be of `type` ("targets[1].name").
QJsonValue member(const std::filesystem::path& path, const QJsonObject& object, const QString& key,
                  const QString& where, QJsonValue::Type type, const char* type_name) {
  const QJsonValue value = object.value(key);
  if (value.isUndefined()) fail(path, Tr::tr("missing key '%1'").arg(where));
  if (value.type() != type) fail(path, Tr::tr("'%1' must be %2").arg(where, Tr::tr(type_name)));
  return value;
}

}  // namespace

void writeTargetsFile(const std::filesystem::path& path, const std::vector<TaughtTarget>& targets) {
  QJsonArray list;
  for (size_t i = 0; i < targets.size(); ++i) {
    const TaughtTarget& t = targets[i];
    if (t.frame != "base" && t.frame != "cam")
      throw std::invalid_argument(Tr::tr("target '%1': frame '%2' is neither base nor cam")
                                      .arg(t.name, QString::fromStdString(t.frame))
                                      .toStdString());
    QJsonArray m;
    for (double v : toRowMajor(t.T_target)) m.append(v);
    list.append(QJsonObject{{"name", t.name},
                            {"frame", QString::fromStdString(t.frame)},
                            {"source", t.source},
                            {"T_target", m}});
  }
  const QJsonObject root{{"format_version", kTargetsFormatVersion}, {"targets", list}};
  QSaveFile file(fileName(path));  // temp file + rename on commit: never half a file
  if (!file.open(QIODevice::WriteOnly))
    fail(path, Tr::tr("cannot open for writing (%1)").arg(file.errorString()));
  file.write(QJsonDocument(root).toJson(QJsonDocument::Indented));
  if (!file.commit()) fail(path, Tr::tr("cannot write (%1)").arg(file.errorString()));
}

std::vector<TaughtTarget> readTargetsFile(const std::filesystem::path& path) {
  QFile file(fileName(path));
  if (!file.exists()) fail(path, Tr::tr("does not exist"));
  if (!file.open(QIODevice::ReadOnly))
    fail(path, Tr::tr("cannot open for reading (%1)").arg(file.errorString()));
  QJsonParseError error;
  const QJsonDocument doc = QJsonDocument::fromJson(file.readAll(), &error);
  if (error.error != QJsonParseError::NoError)
    fail(path, Tr::tr("not valid JSON at byte %1: %2").arg(error.offset).arg(error.errorString()));
  if (!doc.isObject()) fail(path, Tr::tr("expected a JSON object at the top level"));
  const QJsonObject root = doc.object();

  const QJsonValue version =
      member(path, root, "format_version", "format_version", QJsonValue::Double,
             QT_TRANSLATE_NOOP("stria::gui::TargetsFile", "a number"));
  if (version.toDouble() != std::floor(version.toDouble()) || version.toInt() < 1)
    fail(path, Tr::tr("'format_version' must be a positive integer"));
  if (version.toInt() > kTargetsFormatVersion)
    fail(path, Tr::tr("format_version %1 was written by a newer Stria (this one reads up to %2)")
                   .arg(version.toInt())
                   .arg(kTargetsFormatVersion));
  const QJsonArray list = member(path, root, "targets", "targets", QJsonValue::Array,
                                 QT_TRANSLATE_NOOP("stria::gui::TargetsFile", "a list"))
                              .toArray();

  std::vector<TaughtTarget> targets;
  for (int i = 0; i < list.size(); ++i) {
    const QString where = QString("targets[%1]").arg(i);
    if (!list[i].isObject()) fail(path, Tr::tr("'%1' must be an object").arg(where));
    const QJsonObject o = list[i].toObject();
    const char* text = QT_TRANSLATE_NOOP("stria::gui::TargetsFile", "a string");
    TaughtTarget t;
    t.name = member(path, o, "name", where + ".name", QJsonValue::String, text).toString();
    t.frame = member(path, o, "frame", where + ".frame", QJsonValue::String, text)
                  .toString()
                  .toStdString();
    if (t.frame != "base" && t.frame != "cam")
      fail(path, Tr::tr("'%1.frame' is '%2'; expected base or cam")
                     .arg(where, QString::fromStdString(t.frame)));
    if (o.contains("source"))  // optional: a target typed in by hand has none
      t.source = member(path, o, "source", where + ".source", QJsonValue::String, text).toString();
    const QJsonArray m = member(path, o, "T_target", where + ".T_target", QJsonValue::Array,
                                QT_TRANSLATE_NOOP("stria::gui::TargetsFile", "a list"))
                             .toArray();
    std::array<double, 16> values{};
    if (m.size() != 16)
      fail(path, Tr::tr("'%1.T_target' has %2 numbers; expected 16 (row-major 4x4)")
                     .arg(where)
                     .arg(m.size()));
    for (int k = 0; k < 16; ++k) {
      if (!m[k].isDouble() || !std::isfinite(m[k].toDouble()))
        fail(path, Tr::tr("'%1.T_target[%2]' is not a finite number").arg(where).arg(k));
      values[k] = m[k].toDouble();
    }
    try {
      t.T_target = fromRowMajor(values);
    } catch (const std::exception& e) {
      fail(path, Tr::tr("'%1.T_target' is not a rigid transform (%2)")
                     .arg(where, QString::fromStdString(e.what())));
    }
    targets.push_back(t);
  }
  return targets;
}

}  // namespace stria::gui
