#pragma once
/// \file design_check.hpp
/// Is a table the design it claims to be? Detects, with run numbers:
///   - non-design levels: a coded value that the design does not use;
///   - duplicated runs: a non-centre point that appears more often than in
///     the design (e.g. Table 6 as printed: runs 3 and 16 are both (0,-1,0,-1));
///   - missing points: a design point that appears less often (or never),
///     including centre points (the count expected is `centre_points`, or, if
///     negative, the run count minus the non-centre points of the design);
///   - points that are not in the design at all;
///   - for two-level screening designs (PB, factorials whose columns may have
///     been chosen and ordered freely): unbalanced or non-orthogonal columns;
///   - a singular model matrix for the model to be fitted, naming the aliased
///     terms.
/// A problem is an `error`; a replicate beyond the design is a `warning`.

#include "dem/study/design.hpp"
#include "dem/study/model_fit.hpp"

#include <string>
#include <vector>

namespace dem::study {

struct DesignIssue {
    std::string kind;      ///< non_design_level, duplicate, missing, not_in_design, unbalanced, not_orthogonal, singular
    std::string severity;  ///< "error" or "warning"
    std::string message;   ///< names the runs (1-based run labels) and the coded point
};

struct DesignCheck {
    std::vector<DesignIssue> issues;
    bool ok() const;  ///< no errors
    std::string report() const;  ///< one line per issue, or "design check: no problems found"
};

/// Checks a response-surface or full-factorial table against the design it
/// should be (compared as multisets of coded points). `run_labels` name the
/// runs in messages (empty: 1..n).
DesignCheck check_against(const Rows& coded, const Design& expected, int centre_points,
                          const std::vector<int>& run_labels, const std::vector<std::string>& factor_names);

/// Checks a two-level screening table: levels +-1, no repeated runs,
/// balanced and mutually orthogonal columns.
DesignCheck check_two_level(const Rows& coded, const std::vector<int>& run_labels,
                            const std::vector<std::string>& factor_names);

/// Adds a `singular` issue when the model matrix of `terms` is rank deficient.
void check_model_rank(DesignCheck& check, const Rows& coded, const std::vector<Term>& terms,
                      const std::vector<std::string>& factor_names);

/// "(0,-1,0,+1)".
std::string format_point(const std::vector<double>& coded);

}  // namespace dem::study
