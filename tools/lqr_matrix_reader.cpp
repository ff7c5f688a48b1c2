#include "tools/lqr_matrix_reader.h"

#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace tools::lqr_detail {

using aero::yaml_fields::fail_at;
using aero::yaml_fields::line_of;
using aero::yaml_fields::Quantity;
using aero::yaml_fields::Reader;
using aero::yaml_fields::Section;
namespace yf = aero::yaml_fields;

std::string dims(Eigen::Index r, Eigen::Index c) { return std::to_string(r) + "x" + std::to_string(c); }

MatrixRead read_matrix(const Section& s, const std::string& key, Eigen::Index rows, Eigen::Index cols,
                       const std::string& size_why) {
  const Reader& r = s.reader();
  const Section::Entry* e = s.find(key);
  const std::string f = s.field(key);
  const std::string rows_fix = "write " + key + " as a list of rows, e.g. " + key + ": [[1, 0], [0, 1]]";
  MatrixRead out;
  out.ref = {f, line_of(e->key_node.Mark())};
  out.mark = e->value.IsNull() ? e->key_node.Mark() : e->value.Mark();
  if (e->value.IsNull()) r.fail(e->key_node.Mark(), f, "has no value", rows_fix);
  if (e->value.IsScalar()) {
    out.M = Eigen::MatrixXd::Constant(1, 1, yf::read_number(r, e->value, e->key_node.Mark(), f, "the entry"));
  } else {
    if (!e->value.IsSequence()) r.fail(out.mark, f, "must be a list of rows, got " + yf::describe_kind(e->value), rows_fix);
    const YAML::Node& rows_node = e->value;
    if (rows_node.size() == 0) r.fail(out.mark, f, "has no rows", rows_fix);
    std::size_t width = 0;
    std::vector<std::vector<double>> values;
    for (std::size_t i = 0; i < rows_node.size(); ++i) {
      const YAML::Node row = rows_node[i];
      const std::string rf = f + "[" + std::to_string(i) + "]";
      if (!row.IsSequence()) {
        r.fail(row.Mark(), rf, "must be a row (a list of numbers), got " + yf::describe_kind(row), rows_fix);
      }
      if (row.size() == 0) r.fail(row.Mark(), rf, "is an empty row", rows_fix);
      if (i == 0) width = row.size();
      if (row.size() != width) {
        r.fail(row.Mark(), rf,
               "has " + std::to_string(row.size()) + " entries but row 0 has " + std::to_string(width),
               "give every row of " + key + " the same number of entries");
      }
      std::vector<double> v;
      for (std::size_t j = 0; j < row.size(); ++j) {
        v.push_back(yf::read_number(r, row[j], row.Mark(), rf + "[" + std::to_string(j) + "]", "the entry"));
      }
      values.push_back(std::move(v));
    }
    out.M.resize(static_cast<Eigen::Index>(values.size()), static_cast<Eigen::Index>(width));
    for (std::size_t i = 0; i < values.size(); ++i) {
      for (std::size_t j = 0; j < width; ++j) {
        out.M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = values[i][j];
      }
    }
  }
  if ((rows >= 0 && out.M.rows() != rows) || (cols >= 0 && out.M.cols() != cols)) {
    const std::string want = rows >= 0 && cols >= 0 ? dims(rows, cols)
                             : rows >= 0           ? std::to_string(rows) + " rows"
                                                   : std::to_string(cols) + " columns";
    r.fail(out.mark, f, "is " + dims(out.M.rows(), out.M.cols()) + " but must be " + want + " (" + size_why + ")",
           "give " + key + " the size " + want);
  }
  return out;
}

MatrixRead read_diag(const Section& root, const std::string& key, const std::vector<std::string>& names,
                     const std::string& kind) {
  const Section::Entry* e = root.find(key);
  const Section s(root.reader(), e->value, root.field(key), e->key_node.Mark(), names,
                  "weights by " + kind + " name (" + yf::join(names) + ")");
  MatrixRead out;
  out.ref = {root.field(key), line_of(e->key_node.Mark())};
  out.mark = e->value.Mark();
  out.M = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(names.size()), static_cast<Eigen::Index>(names.size()));
  for (std::size_t i = 0; i < names.size(); ++i) {
    const Quantity q = s.quantity({{names[i].c_str(), 1.0}}, false, 0.0, "the weight of " + kind + " " + names[i]);
    if (q.si < 0.0) fail_at(root.reader(), q, "must be >= 0 (a weight)", "give a weight >= 0");
    out.M(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(i)) = q.si;
  }
  return out;
}

}  // namespace tools::lqr_detail
