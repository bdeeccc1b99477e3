// Mean horizontal wave drift force on the 2-D section per unit length, per unit incident amplitude
// squared [N/m per m^2], signed along +x (so positive for waves travelling to +x).
//
// Far field (momentum flux of the incident, reflected and transmitted waves, docs/theory/region_matching.md
// section 10): F = (1/2) rho g n (1 + |R|^2 - |T|^2) zeta^2, n = (1 + 2kh/sinh 2kh)/2; with
// |R|^2 + |T|^2 = 1 this is the paper's eq. 3.1/3.6, F = n rho g |R|^2 zeta^2, and Maruo's
// rho g |R|^2 zeta^2 / 2 in deep water. The paper's appendix eq. A.22 carries an extra factor 1/2: it is
// wrong (it contradicts its own eq. A.23 and Maruo's result).
// Near field (fixed body): the second-order mean pressure -rho <|grad phi|^2>/2 over the wetted sides
// plus the relative wave elevation at the water line, -(rho g/2) <eta^2> n_x on each side.
#pragma once

#include "nami/core/environment.hpp"
#include "nami/hydro/rectangle.hpp"

namespace nami::hydro {

/// Far-field drift force from the reflected and transmitted amplitudes (per unit incident amplitude)
/// of a wave travelling to +x (multiply by -1 for beta = pi): (1/2) rho g n (1 + |R|^2 - |T|^2).
double drift_force_far_field(Complex reflection, Complex transmission, double wavenumber, const Environment& environment);

/// Maruo's deep-water formula rho g |R|^2 / 2 (for comparison).
double drift_force_maruo(Complex reflection, const Environment& environment);

/// Near-field drift force on the fixed body for wave direction 0 (beta = 0) or 1 (beta = pi), by
/// integrating the mean pressure over the sides (Gauss-Legendre in sigma, y = -d + d sigma^3, which
/// absorbs the r^(-2/3) corner singularity of |grad phi|^2) with `points` nodes.
double drift_force_near_field(const FrequencyResult& result, int wave_direction, int points = 40);

// The paper's phase-difference coefficient C_T = cos^2(eps_y - eps_x) (Tasai; Nagasaki eqs. 3.4, 4.3,
// 6.51) is nami::hydro::phase_difference_coefficient in model_test.hpp.

}  // namespace nami::hydro
