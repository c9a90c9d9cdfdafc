#pragma once
// The carrying fluid, as every part of the library sees it.

namespace dda {

struct Fluid
{
    double rho = 1000.0;  //!< density rho_f [kg/m^3]
    double nu  = 1.0e-6;  //!< kinematic viscosity [m^2/s]
};

} // namespace dda
