#include "gvdx/bench/bench_html.h"

#include <algorithm>
#include <fstream>
#include <functional>
#include <sstream>
#include <vector>

namespace gvdx {
namespace {

std::string escaped(const std::string& text) {
  std::string out;
  for (char c : text) {
    if (c == '&')
      out += "&amp;";
    else if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '"')
      out += "&quot;";
    else
      out += c;
  }
  return out;
}

// Bold, inline code and links inside one line of text (already split from its markup).
std::string inlineHtml(const std::string& text) {
  std::string out;
  bool bold = false, code = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    if (!code && text.compare(i, 2, "**") == 0) {
      out += bold ? "</b>" : "<b>";
      bold = !bold;
      ++i;
    } else if (text[i] == '`') {
      out += code ? "</code>" : "<code>";
      code = !code;
    } else if (!code && text[i] == '[') {
      const std::size_t close = text.find("](", i);
      const std::size_t end = close == std::string::npos ? close : text.find(')', close);
      if (end == std::string::npos) {
        out += "[";
        continue;
      }
      out += "<a href=\"" + escaped(text.substr(close + 2, end - close - 2)) + "\">" +
             escaped(text.substr(i + 1, close - i - 1)) + "</a>";
      i = end;
    } else {
      out += escaped(std::string(1, text[i]));
    }
  }
  if (code) out += "</code>";
  if (bold) out += "</b>";
  return out;
}

std::vector<std::string> cellsOf(const std::string& row) {
  std::vector<std::string> cells;
  std::size_t begin = row.find('|') + 1;
  for (std::size_t bar = row.find('|', begin); bar != std::string::npos;
       begin = bar + 1, bar = row.find('|', begin)) {
    std::string cell = row.substr(begin, bar - begin);
    const std::size_t a = cell.find_first_not_of(' '), b = cell.find_last_not_of(' ');
    cells.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
  }
  return cells;
}

std::string tableHtml(const std::vector<std::string>& rows) {
  std::string out = "<table>\n";
  for (std::size_t r = 0; r < rows.size(); ++r) {
    if (r == 1) continue;  // the |---| separator
    const char* tag = r == 0 ? "th" : "td";
    out += "<tr>";
    for (const std::string& cell : cellsOf(rows[r]))
      out += std::string("<") + tag + ">" + inlineHtml(cell) + "</" + tag + ">";
    out += "</tr>\n";
  }
  return out + "</table>\n";
}

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Thumbnails of every run that wrote a trajectory picture, map by map.
std::string thumbnailsHtml(const BenchResults& r) {
  std::string out = "<h2>Runs</h2>\n<div class=\"runs\">\n";
  for (const BenchRun& run : r.runs) {
    if (!run.ok()) continue;
    const std::string picture = benchRunDir(run.map, run.method, run.trial) + "/trajectory.png";
    std::ifstream probe(r.options.out_dir + "/" + picture);
    if (!probe) continue;
    const std::string label = run.map + " " + run.method + " trial " + std::to_string(run.trial);
    out += "<a href=\"" + escaped(picture) + "\" title=\"" + escaped(label) + "\"><img src=\"" +
           escaped(picture) + "\" alt=\"" + escaped(label) + "\" loading=\"lazy\"></a>\n";
  }
  return out + "</div>\n";
}

// After loading, the page states what rendered: every table with rows, every inline figure with
// a drawn extent, every thumbnail decoded (tests read it back from the DOM).
constexpr const char* kSelfCheck = R"(<script>
window.addEventListener('load', () => {
  const tables = [...document.querySelectorAll('table')];
  const svgs = [...document.querySelectorAll('figure svg')];
  const imgs = [...document.querySelectorAll('img')];
  const bad = tables.filter(t => t.rows.length < 2).length
    + svgs.filter(s => { const b = s.getBBox(); return !(b.width > 0 && b.height > 0); }).length
    + imgs.filter(i => !(i.complete && i.naturalWidth > 0)).length;
  document.body.dataset.rendered =
    `tables=${tables.length} figures=${svgs.length} thumbnails=${imgs.length} broken=${bad}`;
});
</script>
)";

constexpr const char* kStyle = R"(<style>
body { font-family: sans-serif; margin: 2em; max-width: 80em; }
table { border-collapse: collapse; margin: 1em 0; font-size: 0.9em; }
th, td { border: 1px solid #bbb; padding: 0.2em 0.5em; text-align: right; }
th:first-child, td:first-child { text-align: left; }
figure { display: inline-block; margin: 0.5em; }
.runs img { width: 120px; margin: 2px; border: 1px solid #ddd; }
</style>
)";

}  // namespace

std::string markdownToHtml(
    const std::string& markdown,
    const std::function<std::string(const std::string& src, const std::string& alt)>& image_html) {
  std::istringstream in(markdown);
  std::string line, out, paragraph;
  std::vector<std::string> table;
  auto flush = [&] {
    if (!table.empty()) out += tableHtml(table);
    if (!paragraph.empty()) out += "<p>" + inlineHtml(paragraph) + "</p>\n";
    table.clear();
    paragraph.clear();
  };
  while (std::getline(in, line)) {
    if (line.starts_with("|")) {
      if (!paragraph.empty()) flush();
      table.push_back(line);
      continue;
    }
    if (!table.empty()) flush();
    std::size_t level = 0;
    while (level < line.size() && line[level] == '#') ++level;
    if (level > 0 && level < line.size() && line[level] == ' ') {
      flush();
      const char digit = char('0' + std::min<std::size_t>(level, 6));
      out.append("<h").append(1, digit).append(">");
      out.append(inlineHtml(line.substr(level + 1)));
      out.append("</h").append(1, digit).append(">\n");
    } else if (line.starts_with("![")) {
      flush();
      const std::size_t close = line.find("](");
      const std::size_t end = close == std::string::npos ? close : line.find(')', close);
      if (end != std::string::npos)
        out += image_html(line.substr(close + 2, end - close - 2), line.substr(2, close - 2));
    } else if (line.empty()) {
      flush();
    } else {
      paragraph += (paragraph.empty() ? "" : " ") + line;
    }
  }
  flush();
  return out;
}

std::string benchReportHtml(const BenchResults& results, const std::string& table_markdown,
                            const std::string& figures_dir) {
  auto figure = [&](const std::string& src, const std::string& alt) {
    const std::string name = src.substr(src.find_last_of('/') + 1);
    std::string svg = readFile(figures_dir + "/" + name.substr(0, name.rfind('.')) + ".svg");
    if (const std::size_t start = svg.find("<svg"); start != std::string::npos)
      svg = svg.substr(start);  // no XML declaration inside HTML
    return "<figure>" + (svg.empty() ? "<p>missing figure " + escaped(alt) + "</p>" : svg) +
           "</figure>\n";
  };
  return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>gvdx "
         "bench</title>\n" +
         std::string(kStyle) + "</head>\n<body>\n" + markdownToHtml(table_markdown, figure) +
         thumbnailsHtml(results) + kSelfCheck + "</body>\n</html>\n";
}

}  // namespace gvdx
