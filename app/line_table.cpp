#include "app/line_table.hpp"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "hstsim/core/error.hpp"
#include "hstsim/io/irregularity_reader.hpp"

namespace hstsim::app {

namespace {
struct Cell {
  std::string text;
  int column = 1;  // 1-based character column of the cell's first character
};

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t\r"), b = s.find_last_not_of(" \t\r");
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

std::vector<Cell> split(const std::string& line) {
  std::vector<Cell> cells;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    const std::string raw = line.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
    const std::size_t lead = raw.find_first_not_of(" \t");
    cells.push_back({trim(raw), static_cast<int>(start + (lead == std::string::npos ? 0 : lead)) + 1});
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return cells;
}
}  // namespace

std::vector<line::LineSection> readSectionsTable(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": line.sections_table: cannot read the sections table");
  const std::string f = file.string();
  auto fail = [&](int row, int column, const std::string& what) {
    throw InputError(f + ":" + std::to_string(row) + ":" + std::to_string(column) + ": line.sections_table: " + what);
  };
  std::map<std::string, std::size_t> col;
  std::vector<line::LineSection> out;
  std::vector<int> rows;
  std::string text;
  int n = 0;
  while (std::getline(in, text)) {
    ++n;
    const std::string t = trim(text);
    if (t.empty() || t[0] == '#') continue;
    const std::vector<Cell> cells = split(text);
    if (col.empty()) {
      for (std::size_t j = 0; j < cells.size(); ++j) {
        static const char* known[] = {"from", "to", "structure", "spans", "girder", "spectrum", "seed", "scale", "friction_scale", "irregularity_file"};
        bool ok = false;
        for (const char* k : known) ok = ok || cells[j].text == k;
        if (!ok) fail(n, cells[j].column, "unknown column '" + cells[j].text + "' (expected from, to, structure, spans, girder, spectrum, seed, scale, friction_scale, irregularity_file)");
        col[cells[j].text] = j;
      }
      for (const char* k : {"from", "to", "structure"})
        if (!col.count(k)) fail(n, 1, std::string("the header needs the column '") + k + "'");
      continue;
    }
    auto cell = [&](const char* name) -> const Cell* {
      const auto it = col.find(name);
      if (it == col.end() || it->second >= cells.size() || cells[it->second].text.empty()) return nullptr;
      return &cells[it->second];
    };
    auto number = [&](const Cell& c, const char* what) {
      double v = 0;
      const auto r = std::from_chars(c.text.data(), c.text.data() + c.text.size(), v);
      if (r.ec != std::errc() || r.ptr != c.text.data() + c.text.size()) fail(n, c.column, std::string(what) + ": expected a number, got '" + c.text + "'");
      return v;
    };
    line::LineSection s;
    for (const char* k : {"from", "to", "structure"})
      if (!cell(k)) fail(n, 1, std::string("the row has no '") + k + "'");
    s.from = number(*cell("from"), "from");
    s.to = number(*cell("to"), "to");
    if (!(s.to > s.from)) fail(n, cell("to")->column, "to must be greater than from");
    const Cell& st = *cell("structure");
    if (st.text == "embankment") s.structure = line::Structure::kEmbankment;
    else if (st.text == "viaduct") s.structure = line::Structure::kViaduct;
    else if (st.text == "tunnel") s.structure = line::Structure::kTunnel;
    else fail(n, st.column, "unknown structure '" + st.text + "' (expected embankment, viaduct or tunnel)");
    if (const Cell* c = cell("spans")) {
      std::istringstream words(c->text);
      std::string w;
      while (words >> w) {
        const std::size_t star = w.find('*');
        double count = 1, length = 0;
        Cell part{w, c->column};
        if (star != std::string::npos) {
          count = number(Cell{w.substr(0, star), c->column}, "spans (N*L)");
          part.text = w.substr(star + 1);
        }
        length = number(part, "spans");
        if (!(length > 0) || count < 1 || count != std::floor(count)) fail(n, c->column, "spans: expected positive lengths and whole counts N in N*L, got '" + w + "'");
        for (int i = 0; i < static_cast<int>(count); ++i) s.spans.push_back(length);
      }
    }
    if (const Cell* c = cell("girder")) s.girder = std::filesystem::absolute(file.parent_path() / c->text).lexically_normal().string();
    if (s.structure == line::Structure::kViaduct) {
      double sum = 0;
      for (double x : s.spans) sum += x;
      const int at = cell("spans") ? cell("spans")->column : 1;
      if (s.spans.empty()) fail(n, at, "a viaduct needs its spans");
      if (std::abs(sum - (s.to - s.from)) > 1e-6 * std::max(1.0, s.to - s.from))
        fail(n, at, "the spans (sum " + line::detail::num(sum) + " m) must fill the viaduct's chainage from..to (" + line::detail::num(s.to - s.from) + " m)");
      if (s.girder.empty()) fail(n, 1, "a viaduct needs its girder type");
    } else if (cell("spans") || cell("girder")) {
      fail(n, (cell("spans") ? cell("spans") : cell("girder"))->column, "spans and girder belong to viaducts");
    }
    if (cell("spectrum") || cell("seed") || cell("scale") || cell("irregularity_file")) {
      line::SectionIrregularity ir;
      if (const Cell* c = cell("spectrum")) {
        if (c->text == "chinese_hsr") ir.spectrum = line::IrregularitySpectrum::kChineseHsr;
        else if (c->text == "german_low") ir.spectrum = line::IrregularitySpectrum::kGermanLow;
        else if (c->text == "german_high") ir.spectrum = line::IrregularitySpectrum::kGermanHigh;
        else fail(n, c->column, "unknown spectrum '" + c->text + "' (expected chinese_hsr, german_low or german_high)");
      }
      if (const Cell* c = cell("seed")) {
        const double v = number(*c, "seed");
        if (v < 0 || v != std::floor(v) || v > 2147483647.0) fail(n, c->column, "seed: expected a whole number >= 0");
        ir.seed = static_cast<int>(v);
      }
      if (const Cell* c = cell("scale")) {
        ir.scale = number(*c, "scale");
        if (ir.scale < 0) fail(n, c->column, "scale: expected >= 0");
      }
      if (const Cell* c = cell("irregularity_file")) {
        if (cell("spectrum") || cell("seed")) fail(n, c->column, "irregularity_file: a measured irregularity has no spectrum or seed (leave those cells empty)");
        ir.file = std::filesystem::absolute(file.parent_path() / c->text).lexically_normal().string();
      }
      s.irregularity = ir;
    }
    if (const Cell* c = cell("friction_scale")) {
      s.friction_scale = number(*c, "friction_scale");
      if (s.friction_scale < 0 || s.friction_scale > 2) fail(n, c->column, "friction_scale: expected a value in [0, 2]");
    }
    out.push_back(std::move(s));
    rows.push_back(n);
  }
  if (col.empty()) throw InputError(f + ":1:1: line.sections_table: no header row (from,to,structure,...)");
  if (out.empty()) throw InputError(f + ":" + std::to_string(n) + ":1: line.sections_table: no sections");
  std::size_t at = 0;
  const std::string e = line::sectionsError(out, &at);
  if (!e.empty()) fail(rows[at], 1, e);
  return out;
}

line::TrackIrregularity readMeasuredIrregularity(const std::string& file) {
  const io::MeasuredIrregularity m = io::readIrregularityFile(file);
  return line::TrackIrregularity::fromRails(m.start, m.spacing, m.z_left, m.z_right, m.y_left, m.y_right, file);
}

std::vector<line::MeasuredField> readMeasuredFields(const std::vector<line::LineSection>& sections) {
  std::vector<line::MeasuredField> out;
  for (const line::LineSection& s : sections) {
    if (!s.irregularity || s.irregularity->file.empty()) continue;
    const std::string& f = s.irregularity->file;
    bool seen = false;
    for (const line::MeasuredField& m : out) seen = seen || m.file == f;
    if (!seen) out.push_back({f, readMeasuredIrregularity(f)});
  }
  return out;
}

}  // namespace hstsim::app
