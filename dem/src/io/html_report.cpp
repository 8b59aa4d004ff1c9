#include "dem/io/html_report.hpp"

#include "dem/io/atomic_file.hpp"

#include <stdexcept>

namespace dem::io {

namespace {

const char* const style_sheet =
    "body{font-family:system-ui,Arial,sans-serif;max-width:72rem;margin:2rem auto;padding:0 1rem;color:#222}"
    "table{border-collapse:collapse;margin:0.8rem 0}th,td{border:1px solid #bbb;padding:0.25rem 0.6rem;"
    "text-align:right}th{background:#eee}td:first-child,th:first-child{text-align:left}"
    "caption{caption-side:top;text-align:left;font-style:italic;padding-bottom:0.3rem}"
    ".ok{background:#e6f4e6}.fail{background:#fbe3e3;font-weight:600}.note{background:#fff6d8}"
    "p.fail,p.ok,p.note{padding:0.5rem 0.8rem;border-radius:4px}"
    "figure{display:inline-block;margin:0.5rem 1rem 0.5rem 0;vertical-align:top}"
    "figure img{max-width:34rem;border:1px solid #ddd}figcaption{font-size:0.9rem;color:#555}";

}  // namespace

HtmlReport::HtmlReport(std::string title) : title_(std::move(title)) { heading(title_, 1); }

std::string HtmlReport::escape(const std::string& t)
{
    std::string o;
    o.reserve(t.size());
    for (char c : t) {
        switch (c) {
        case '&': o += "&amp;"; break;
        case '<': o += "&lt;"; break;
        case '>': o += "&gt;"; break;
        case '"': o += "&quot;"; break;
        case '\'': o += "&#39;"; break;
        default: o += c;
        }
    }
    return o;
}

void HtmlReport::heading(const std::string& text, int level)
{
    if (level < 1 || level > 4) throw std::invalid_argument("html report: heading level " + std::to_string(level) + " is outside [1, 4]");
    const std::string h = "h" + std::to_string(level);
    body_ += "<" + h + ">" + escape(text) + "</" + h + ">\n";
}

void HtmlReport::paragraph(const std::string& text, const std::string& css_class)
{
    body_ += css_class.empty() ? "<p>" : "<p class=\"" + escape(css_class) + "\">";
    body_ += escape(text) + "</p>\n";
}

void HtmlReport::bullets(const std::vector<std::string>& items)
{
    body_ += "<ul>\n";
    for (const auto& i : items) body_ += "<li>" + escape(i) + "</li>\n";
    body_ += "</ul>\n";
}

void HtmlReport::table(const std::vector<std::string>& header, const std::vector<std::vector<HtmlCell>>& rows,
                       const std::string& caption)
{
    body_ += "<table>\n";
    if (!caption.empty()) body_ += "<caption>" + escape(caption) + "</caption>\n";
    body_ += "<tr>";
    for (const auto& h : header) body_ += "<th>" + escape(h) + "</th>";
    body_ += "</tr>\n";
    for (const auto& r : rows) {
        if (r.size() != header.size())
            throw std::invalid_argument("html report: table '" + caption + "' has a row of " + std::to_string(r.size()) +
                                        " cells under " + std::to_string(header.size()) + " headings");
        body_ += "<tr>";
        for (const auto& c : r)
            body_ += (c.css_class.empty() ? std::string("<td>") : "<td class=\"" + escape(c.css_class) + "\">") +
                     escape(c.text) + "</td>";
        body_ += "</tr>\n";
    }
    body_ += "</table>\n";
}

void HtmlReport::figure(const std::string& path, const std::string& caption) { figures({path}, {caption}); }

void HtmlReport::figures(const std::vector<std::string>& paths, const std::vector<std::string>& captions)
{
    body_ += "<div>\n";
    for (std::size_t i = 0; i < paths.size(); ++i) {
        const std::string cap = i < captions.size() ? captions[i] : "";
        body_ += "<figure><img src=\"" + escape(paths[i]) + "\" alt=\"" + escape(cap) + "\"><figcaption>" + escape(cap) +
                 "</figcaption></figure>\n";
    }
    body_ += "</div>\n";
}

void HtmlReport::link(const std::string& path, const std::string& text)
{
    body_ += "<p><a href=\"" + escape(path) + "\">" + escape(text) + "</a></p>\n";
}

std::string HtmlReport::html() const
{
    return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + escape(title_) +
           "</title>\n<style>" + style_sheet + "</style>\n</head>\n<body>\n" + body_ + "</body>\n</html>\n";
}

void HtmlReport::write(const std::filesystem::path& file) const { write_file_atomic(file, html()); }

}  // namespace dem::io
