#include "formats/muscle_table.h"

#include "formats/mot.h"
#include "formats/numbers.h"
#include "lib/muscle/activation_source.h"

namespace sinew {
namespace {

std::string suffix(MuscleTableKind kind) {
  switch (kind) {
    case MuscleTableKind::Activation:
      return ".activation";
    case MuscleTableKind::ForceScale:
      return ".force_scale";
    default:
      return "";
  }
}

// The muscle a column names (its name, or its name and the kind's suffix); an unknown one
// is an Error at `where`.
int column_muscle(const Rig& rig, const std::string& column, MuscleTableKind kind,
                  const SourceLocation& where) {
  const std::string end = suffix(kind);
  const bool suffixed = column.size() > end.size() &&
                        column.compare(column.size() - end.size(), end.size(), end) == 0;
  return muscle_index(rig, suffixed ? column.substr(0, column.size() - end.size()) : column, where);
}

}  // namespace

std::vector<std::pair<int, TimeCurve>> muscle_curves(const Rig& rig, const CoordinateTable& table,
                                                     MuscleTableKind kind) {
  const SourceLocation labels{table.source, table.label_line};
  std::vector<std::pair<int, TimeCurve>> curves;
  std::vector<bool> seen(rig.muscles.size(), false);
  for (std::size_t c = 0; c < table.columns.size(); ++c) {
    const int muscle = column_muscle(rig, table.columns[c], kind, labels);
    if (seen[muscle])
      throw Error(labels, "muscle " + rig.muscles[muscle].name + " has two columns");
    seen[muscle] = true;
    std::vector<double> values;
    for (std::size_t k = 0; k < table.rows.size(); ++k) {
      const double value = table.rows[k][c];
      const bool valid =
          kind == MuscleTableKind::ForceScale ? value >= 0 : value >= 0 && value <= 1;
      if (!valid) {
        const int line = k < table.row_lines.size() ? table.row_lines[k] : 0;
        throw Error(
            {table.source, line},
            "muscle " + rig.muscles[muscle].name + ": " +
                (kind == MuscleTableKind::ForceScale ? "force scale " : "activation ") +
                format_double(value) +
                (kind == MuscleTableKind::ForceScale ? " is negative" : " is outside [0, 1]"));
      }
      values.push_back(value);
    }
    if (values.empty()) throw Error({table.source, table.label_line}, "the table has no rows");
    curves.emplace_back(muscle, TimeCurve(table.times, values));
  }
  if (curves.empty()) {
    throw Error(labels, "the table names none of the muscles of rig '" + rig.name + "' (" +
                            muscle_names(rig) + ")");
  }
  return curves;
}

std::vector<std::pair<int, TimeCurve>> read_muscle_curves(const std::string& path, const Rig& rig,
                                                          MuscleTableKind kind) {
  return muscle_curves(rig, read_mot_file(path).table,
                       kind);  // inDegrees means nothing here: no warning
}

CoordinateTable muscle_table(const Rig& rig, const std::vector<double>& times,
                             const std::vector<Eigen::VectorXd>& values, MuscleTableKind kind) {
  CoordinateTable table;
  for (const Muscle& muscle : rig.muscles) table.columns.push_back(muscle.name + suffix(kind));
  table.times = times;
  for (const Eigen::VectorXd& row : values)
    table.rows.emplace_back(row.data(), row.data() + row.size());
  return table;
}

}  // namespace sinew
