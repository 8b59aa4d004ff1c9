#pragma once
/// \file compare.hpp
/// Measured against predicted: residuals standardised by the measurement
/// uncertainty, aggregate errors and the lack-of-fit test (`clamdem compare`).
///
/// Standard uncertainty u of a record's value (the mean of n specimens):
///   - the `uncertainty` column when given (the standard uncertainty of the
///     mean), times sqrt(replicate_variance_factor(n)) when n > 1, because a
///     residual standardised by a replicate-estimated u follows Student's t
///     with n - 1 dof, whose variance is (n - 1)/(n - 3);
///   - else from the specimen range, uncertainty_from_range(max - min, n);
///   - rates with a count: the binomial u = sqrt(p~ (1 - p~) / n) with
///     p~ = (count + 1)/(n + 2) (never 0, even for 0/10 or 10/10);
///   - else an InputError: a comparison needs a scatter to compare against.
/// Per record: z = (measured - predicted)/u; relative error |measured -
/// predicted| / |measured| (the paper's e).
/// Aggregates: mean relative error, RMSE per observable (its own unit),
/// chi2 = sum z^2 on N dof, chi2/dof, and the lack-of-fit p value
/// P(chi2_N >= chi2): the probability of a misfit this large from the
/// measurement scatter alone. A record "fails" when |z| > 2 (outside the 95 %
/// band of its scatter); a lack-of-fit p < 0.01 says the model as a whole
/// does not fit.
#include "dem/study/comparison.hpp"
#include "dem/study/measurements.hpp"

#include <map>
#include <string>
#include <vector>

namespace dem::study {

double record_uncertainty(const Measurement& m);

struct RecordResidual {
    std::size_t record = 0, condition = 0;
    std::string observable, where;
    double measured = 0, predicted = 0, u = 0, z = 0, relative_error = 0;
    bool fails = false;
};

struct CompareStats {
    std::vector<RecordResidual> rows;
    double mean_relative_error = 0, chi2 = 0, dof = 0, chi2_per_dof = 0, p = 1, rms_z = 0;
    std::map<std::string, double> rmse;   ///< by observable
    std::size_t failing = 0;
};

/// Statistics over the records whose index is in `use` (all when empty).
/// `predicted[c]` holds the observables at condition c (conditions_of order).
CompareStats compare_stats(const MeasurementSet& set, const std::vector<Condition>& conditions,
                           const std::vector<Observables>& predicted, const std::vector<std::size_t>& use = {});

}  // namespace dem::study
