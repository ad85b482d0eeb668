#pragma once
// report.html (docs/bench.md): the bench's one-page report beside table.md. It holds the same
// tables and text as table.md, every figure as inline SVG (vector, the browser's own fonts), and
// one thumbnail per run linking to its trajectory picture. It loads nothing from the network: the
// figures are in the page, the thumbnails are the run folders' own files, relative to it.

#include <functional>
#include <string>

#include "gvdx/bench/benchmark.h"

namespace gvdx {

/// The page for results whose table.md text is table_markdown; figures_dir holds the SVGs the
/// markdown's images name (their PNGs, with .svg for .png).
std::string benchReportHtml(const BenchResults& results, const std::string& table_markdown,
                            const std::string& figures_dir);

/// The markdown subset table.md is written in, as HTML: headings, paragraphs, pipe tables, bold,
/// inline code, links and images (images through image_html(src, alt)).
std::string markdownToHtml(
    const std::string& markdown,
    const std::function<std::string(const std::string& src, const std::string& alt)>& image_html);

}  // namespace gvdx
