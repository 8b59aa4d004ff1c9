#pragma once
/// \file air_drag.hpp
/// Key: air_drag (drop test). Quadratic air drag during the free fall from
/// rest over the drop height h:
///   m dv/dt = m g - 1/2 rho C_d A v^2,
///   v_t = sqrt(2 m g / (rho C_d A))                 (terminal speed),
///   v(h) = v_t sqrt(1 - exp(-2 g h / v_t^2))        (impact speed),
/// evaluated as v^2 = (g/k) (-expm1(-2 k h)), k = rho C_d A / (2 m), so the
/// limit C_d -> 0 is smooth and C_d = 0 gives sqrt(2 g h) exactly.
/// The clam falls without turning; the drag only sets the impact speed.
/// Parameters: drag_coefficient C_d [-] in [0, 5] (default 0: off),
/// air_density rho [kg/m^3] in [0, 10] (default 1.204, air at 20 C),
/// frontal_area A [m^2] >= 0 (default 0: the projected area of the placed
/// clam on the plate plane, pi/4 dx dy of the bounding box of the rotated
/// particles, radii included).
/// Example YAML: air_drag: {drag_coefficient: 0.5, air_density: 1.204, frontal_area: 0}
/// See also: drop_test.hpp.

namespace dem::experiments {

struct AirDrag {
    double drag_coefficient = 0;  ///< C_d, [0, 5]
    double air_density = 1.204;   ///< rho, kg/m^3, [0, 10]
    double frontal_area = 0;      ///< A, m^2 (0: projected area of the placed clam)
};

/// v_t = sqrt(2 m g / (rho C_d A)), m/s; infinity when rho C_d A = 0.
double terminal_speed(double mass, double g, double drag_coefficient, double air_density, double area);

/// Impact speed after falling h from rest with quadratic drag (above), m/s.
double impact_speed(double height, double mass, double g, double drag_coefficient, double air_density,
                    double area);

}  // namespace dem::experiments
