#pragma once
/// \file study_plots.hpp
/// The standard plots of a calibration stage, as dem::plot figures:
/// a Pareto chart of |t| with the t critical value, studentised residuals
/// against predicted values, predicted against actual with the line y = x,
/// and contour plots of a fitted surface for a pair of factors (the others at
/// their centre, 0 coded) with the design points overlaid.

#include "dem/io/svg_plot.hpp"
#include "dem/study/effects.hpp"
#include "dem/study/factor.hpp"
#include "dem/study/model_fit.hpp"

#include <string>

namespace dem::study {

plot::Figure pareto_figure(const EffectsAnalysis& a, const std::string& title);
plot::Figure residual_figure(const ModelFit& m, const std::string& response);
plot::Figure predicted_vs_actual_figure(const ModelFit& m, const std::string& response);
/// Factors i and j in actual units on the axes (log axes for log-coded factors).
plot::Figure contour_figure(const ModelFit& m, const std::vector<Factor>& f, std::size_t i, std::size_t j,
                            const std::string& response, double target);

}  // namespace dem::study
