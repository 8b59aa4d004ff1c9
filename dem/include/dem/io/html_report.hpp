#pragma once
/// \file html_report.hpp
/// A self-contained HTML report: headings, paragraphs, tables, figures and
/// links, written atomically. Figures are referenced by a path relative to the
/// report (SVG or PNG files written beside it), so the report, its plots and
/// its CSV/JSON stay one folder that a browser opens without a server.
///
/// All text is HTML-escaped; the report never contains scripts. A table cell
/// may be given a class (`ok`, `fail`, `note`) that the built-in style sheet
/// colours, so "where it fails" stands out.

#include <filesystem>
#include <string>
#include <vector>

namespace dem::io {

/// One table cell: text and an optional CSS class (ok, fail, note or empty).
struct HtmlCell {
    std::string text, css_class;
    HtmlCell(std::string t = {}, std::string c = {}) : text(std::move(t)), css_class(std::move(c)) {}
    HtmlCell(const char* t) : text(t) {}
};

class HtmlReport {
public:
    explicit HtmlReport(std::string title);
    void heading(const std::string& text, int level = 2);  ///< level in [1, 4]
    void paragraph(const std::string& text, const std::string& css_class = "");
    void bullets(const std::vector<std::string>& items);
    void table(const std::vector<std::string>& header, const std::vector<std::vector<HtmlCell>>& rows,
               const std::string& caption = "");
    /// An image (SVG or PNG) at `relative_path`, with a caption.
    void figure(const std::string& relative_path, const std::string& caption = "");
    /// Several figures side by side (before/after).
    void figures(const std::vector<std::string>& relative_paths, const std::vector<std::string>& captions);
    void link(const std::string& relative_path, const std::string& text);
    /// The finished document.
    std::string html() const;
    /// Writes html() atomically to `file`.
    void write(const std::filesystem::path& file) const;

    /// `text` with &, <, >, " and ' escaped.
    static std::string escape(const std::string& text);

private:
    std::string title_, body_;
};

}  // namespace dem::io
