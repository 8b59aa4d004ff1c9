// clamdem plot TABLE... --x COLUMN --y COLUMN...: an x-y plot (SVG) of
// columns of one or more tables, for the results that no command plots
// itself (the OpenFOAM postProcessing files, a sweep's CSV) and to lay runs
// over each other (two drops' force.csv). Each --y is drawn from every
// TABLE; with several tables its legend entry names the table.
//
// A TABLE is either
//   - a CSV file: a header row of column names, then comma-separated numbers
//     (series.csv, force.csv, sweep.csv), or
//   - a whitespace-separated table whose column names are the last comment
//     line ('#') before the data, as OpenFOAM's postProcessing .dat files
//     write them ("# Time Fx Fy Fz ...").
// A COLUMN is a column name, or |A,B,C| for the magnitude sqrt(A^2 + B^2 +
// C^2) of several columns. Values that are not numbers are errors naming
// file, line and column; nan is a gap in the line.
#include "commands.hpp"

#include "dem/io/svg_plot.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace clamdem {

namespace fs = std::filesystem;

namespace {

struct Table {
    std::vector<std::string> names;
    std::vector<std::vector<double>> columns;
};

std::vector<std::string> split(const std::string& line, bool csv)
{
    std::vector<std::string> out;
    if (csv) {
        std::string cell;
        std::istringstream in(line);
        while (std::getline(in, cell, ',')) {
            const auto a = cell.find_first_not_of(" \t\r"), b = cell.find_last_not_of(" \t\r");
            out.push_back(a == std::string::npos ? "" : cell.substr(a, b - a + 1));
        }
        if (!line.empty() && line.back() == ',') out.emplace_back();
    } else {
        std::istringstream in(line);
        for (std::string w; in >> w;) out.push_back(w);
    }
    return out;
}

Table read_table(const fs::path& file)
{
    std::ifstream in(file);
    if (!in) throw dem::InputError(file.string() + ": cannot open the file");
    Table t;
    std::string line, last_comment;
    bool csv = false, have_header = false;
    long number = 0;
    while (std::getline(in, line)) {
        ++number;
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.find_first_not_of(" \t") == std::string::npos) continue;
        if (line[line.find_first_not_of(" \t")] == '#') {
            if (!have_header) last_comment = line.substr(line.find('#') + 1);
            continue;
        }
        if (!have_header) {
            // The first line that is not a comment: a CSV header, or data
            // named by the last comment.
            if (line.find(',') != std::string::npos) {
                csv = true;
                t.names = split(line, true);
                have_header = true;
                t.columns.assign(t.names.size(), {});
                continue;
            }
            t.names = split(last_comment, false);
            if (t.names.empty())
                throw dem::InputError(file.string() + ":" + std::to_string(number) +
                                      ": no column names (a CSV header row, or a '# name name ...' comment line "
                                      "before whitespace-separated data)");
            have_header = true;
            t.columns.assign(t.names.size(), {});
        }
        const std::vector<std::string> cells = split(line, csv);
        if (cells.size() != t.names.size())
            throw dem::InputError(file.string() + ":" + std::to_string(number) + ": " + std::to_string(cells.size()) +
                                  " values, but the header names " + std::to_string(t.names.size()) + " columns");
        for (std::size_t c = 0; c < cells.size(); ++c) {
            char* end = nullptr;
            const double v = std::strtod(cells[c].c_str(), &end);
            if (cells[c].empty() || *end)
                throw dem::InputError(file.string() + ":" + std::to_string(number) + ": column '" + t.names[c] +
                                      "': '" + cells[c] + "' is not a number");
            t.columns[c].push_back(v);
        }
    }
    if (!have_header) throw dem::InputError(file.string() + ": no data (an empty table)");
    if (t.columns.empty() || t.columns[0].empty()) throw dem::InputError(file.string() + ": no data rows");
    return t;
}

// The values of COLUMN: a name, or |A,B,...| (the magnitude).
std::vector<double> column(const Table& t, const fs::path& file, const std::string& spec)
{
    const auto find = [&](const std::string& name) -> const std::vector<double>& {
        for (std::size_t c = 0; c < t.names.size(); ++c)
            if (t.names[c] == name) return t.columns[c];
        std::string valid;
        for (const auto& n : t.names) valid += (valid.empty() ? "" : ", ") + n;
        throw dem::InputError(file.string() + ": no column '" + name + "'; columns: " + valid);
    };
    if (spec.size() > 2 && spec.front() == '|' && spec.back() == '|') {
        std::vector<double> m(t.columns[0].size(), 0.0);
        for (const std::string& part : split(spec.substr(1, spec.size() - 2), true)) {
            const std::vector<double>& v = find(part);
            for (std::size_t i = 0; i < m.size(); ++i) m[i] += v[i] * v[i];
        }
        for (double& v : m) v = std::sqrt(v);
        return m;
    }
    return find(spec);
}

}  // namespace

int cmd_plot(int argc, char** argv)
{
    const char* usage =
        "usage: clamdem plot TABLE [TABLE...] --x COLUMN --y COLUMN [--label TEXT] [--y COLUMN [--label TEXT]]...\n"
        "                    [--output FILE.svg] [--title TEXT] [--xlabel TEXT] [--ylabel TEXT]\n"
        "                    [--xscale F] [--yscale F] [--log-x] [--log-y] [--markers] [--hline Y[=LABEL]]...\n"
        "  An x-y plot (SVG) of columns of TABLE: a CSV file with a header row, or a\n"
        "  whitespace-separated table named by its last '#' comment line (OpenFOAM's\n"
        "  postProcessing .dat files). COLUMN: a column name, or |A,B,C| for the magnitude\n"
        "  sqrt(A^2 + B^2 + C^2). --label names the --y before it in the legend (default: the\n"
        "  column). Every --y is drawn from every TABLE; with several tables the legend\n"
        "  entry is 'LABEL (TABLE)'. --xscale/--yscale multiply the values (e.g. 1e3 for\n"
        "  s -> ms); on --log-x/--log-y a point <= 0 is left out (a gap, counted in the\n"
        "  output line). Default output: the first TABLE with the extension .svg. Examples:\n"
        "    clamdem plot postProcessing/demCoupling/0/clamLoads.dat --x Time --xscale 1e3 \\\n"
        "        --xlabel 'time (ms)' --y '|Fx,Fy,Fz|' --label '|F|' --y Fz --ylabel 'force (N)'\n"
        "    clamdem plot drop_95/force.csv drop_135/force.csv --x time_s --y plate_force_N --output drops.svg\n";
    std::vector<fs::path> files;
    fs::path output;
    std::string x;
    std::vector<std::pair<std::string, std::string>> ys;  // column, label
    std::vector<std::pair<double, std::string>> hlines;
    dem::plot::Figure fig;
    double xscale = 1, yscale = 1;
    bool markers = false;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "-h" || a == "--help") {
            std::cout << usage;
            return exit_done;
        } else if (a == "--x") {
            x = option_value("plot", argc, argv, i);
        } else if (a == "--y") {
            ys.emplace_back(option_value("plot", argc, argv, i), "");
        } else if (a == "--label") {
            const std::string label = option_value("plot", argc, argv, i);
            if (ys.empty()) throw UsageError("clamdem plot: --label names the --y before it; give --y first");
            ys.back().second = label;
        } else if (a == "--output") {
            output = option_value("plot", argc, argv, i);
        } else if (a == "--title") {
            fig.title = option_value("plot", argc, argv, i);
        } else if (a == "--xlabel") {
            fig.x_axis.label = option_value("plot", argc, argv, i);
        } else if (a == "--ylabel") {
            fig.y_axis.label = option_value("plot", argc, argv, i);
        } else if (a == "--xscale") {
            xscale = number_option("plot", "--xscale", option_value("plot", argc, argv, i), -1e30, 1e30);
        } else if (a == "--yscale") {
            yscale = number_option("plot", "--yscale", option_value("plot", argc, argv, i), -1e30, 1e30);
        } else if (a == "--log-x") {
            fig.x_axis.log = true;
        } else if (a == "--log-y") {
            fig.y_axis.log = true;
        } else if (a == "--markers") {
            markers = true;
        } else if (a == "--hline") {
            const std::string v = option_value("plot", argc, argv, i);
            const auto eq = v.find('=');
            hlines.emplace_back(number_option("plot", "--hline", v.substr(0, eq).c_str(), -1e300, 1e300),
                                eq == std::string::npos ? "" : v.substr(eq + 1));
        } else if (!a.empty() && a[0] != '-') {
            files.emplace_back(a);
        } else {
            throw UsageError("clamdem plot: unexpected argument '" + a + "' (see --help)");
        }
    }
    if (files.empty()) throw UsageError("clamdem plot: give the table file (see --help)");
    if (x.empty() || ys.empty()) throw UsageError("clamdem plot: give --x COLUMN and at least one --y COLUMN (see --help)");
    if (output.empty()) output = fs::path(files[0]).replace_extension(".svg");

    std::size_t points = 0;
    for (const fs::path& file : files) {
        const Table t = read_table(file);
        std::vector<double> xv = column(t, file, x);
        for (double& v : xv) v *= xscale;
        points += xv.size();
        for (const auto& [spec, label] : ys) {
            dem::plot::Series s;
            s.label = label.empty() ? spec : label;
            if (files.size() > 1) s.label += " (" + file.string() + ")";
            s.x = xv;
            s.y = column(t, file, spec);
            for (double& v : s.y) v *= yscale;
            s.style = markers ? dem::plot::Style::line_markers : dem::plot::Style::line;
            fig.series.push_back(std::move(s));
        }
    }
    // A log axis cannot show values <= 0: they become gaps (as nan does),
    // and the count is said.
    std::size_t dropped = 0, gaps = 0;
    for (auto& sr : fig.series)
        for (std::size_t i = 0; i < sr.x.size(); ++i)
            if (std::isnan(sr.x[i]) || std::isnan(sr.y[i])) {
                ++gaps;  // nan in the table: a gap, counted too
            } else if ((fig.x_axis.log && sr.x[i] <= 0) || (fig.y_axis.log && sr.y[i] <= 0)) {
                sr.x[i] = sr.y[i] = std::nan("");
                ++dropped;
            }
    if (fig.x_axis.label.empty()) fig.x_axis.label = x;
    if (fig.y_axis.label.empty() && ys.size() == 1) fig.y_axis.label = ys[0].second.empty() ? ys[0].first : ys[0].second;
    for (const auto& [y, label] : hlines) fig.ref_lines.push_back(dem::plot::RefLine::horizontal(y, label));
    if (fig.title.empty()) {
        for (const fs::path& file : files) fig.title += (fig.title.empty() ? "" : ", ") + file.filename().string();
        if (files.size() > 3) fig.title = std::to_string(files.size()) + " tables";
    }
    try {
        dem::plot::write_svg(output, fig);
    } catch (const dem::plot::PlotError& e) {
        std::string names;
        for (const fs::path& file : files) names += (names.empty() ? "" : ", ") + file.string();
        throw dem::InputError(names + ": " + e.what());
    }
    std::cout << "clamdem plot: " << output.string() << " (" << fig.series.size() << " series from " << files.size()
              << (files.size() == 1 ? " table, " : " tables, ") << points << " rows";
    if (dropped) std::cout << "; " << dropped << (dropped == 1 ? " point" : " points") << " <= 0 left out of the log axis";
    if (gaps) std::cout << "; " << gaps << (gaps == 1 ? " point" : " points") << " nan (gaps)";
    std::cout << ")\n";
    return exit_done;
}

}  // namespace clamdem
