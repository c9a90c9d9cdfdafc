#pragma once
// Internal (not installed): the small helpers the threshold experiments and the landform
// builder share, and the fluid-force and bed classes -- pi, number formatting for messages, and argument checks that throw
// dda::Error prefixed with the name of the caller ("dda::SingleGrainThreshold: ...").

#include "dda/ContactLaw.hpp"
#include "dda/Error.hpp"
#include "dda/Fluid.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace dda {
namespace detail {

constexpr double pi = 3.14159265358979323846;

//! x with 6 significant digits, for messages
template<class T>
std::string str(const T& x)
{
    std::ostringstream os;
    os.precision(6);
    os << x;
    return os.str();
}

//! Throws dda::Error("<who>: <what>")
struct Checks
{
    const char* who;

    [[noreturn]] void fail(const std::string& what) const
    {
        throw Error(std::string(who) + ": " + what);
    }

    void requirePositive(double x, const char* name) const
    {
        if (!(x > 0.0) || !std::isfinite(x))
            fail(std::string(name) + " must be > 0, got " + str(x));
    }

    void requireNonNegative(double x, const char* name) const
    {
        if (!(x >= 0.0) || !std::isfinite(x))
            fail(std::string(name) + " must be >= 0, got " + str(x));
    }

    //! rho > 0 and nu > 0, both finite
    void requireFluid(const Fluid& fluid) const
    {
        if (!(fluid.rho > 0.0) || !std::isfinite(fluid.rho) || !(fluid.nu > 0.0)
            || !std::isfinite(fluid.nu))
            fail("the fluid needs rho > 0 and nu > 0, got rho " + str(fluid.rho)
                 + " kg/m^3, nu " + str(fluid.nu) + " m^2/s");
    }

    //! (nx, ny) scaled to unit length; a zero or non-finite vector fails
    void unitBedNormal(double nx, double ny, double& ux, double& uy) const
    {
        const double m = std::hypot(nx, ny);
        if (!(m > 0.0) || !std::isfinite(m))
            fail("bed normal (" + str(nx) + " " + str(ny)
                 + ") must be a non-zero finite vector");
        ux = nx/m;
        uy = ny/m;
    }

    //! rho_s > rho_f; why is appended to the message
    void requireDenserThanFluid(double rhoS, double rhoF, const char* why = "") const
    {
        if (!(rhoS > rhoF) || !std::isfinite(rhoS))
            fail("grain density " + str(rhoS) + " kg/m^3 must exceed the fluid's " + str(rhoF)
                 + " kg/m^3" + why);
    }

    //! The contact settings with knScaled applied: knScaled > 0 (finite): kn = knScaled W/d
    //! and kt scaled with it (kt/kn as given); otherwise as given. kn must end up > 0.
    ContactSettings scaledContact(ContactSettings contact, double knScaled, double W,
                                  double d) const
    {
        if (std::isfinite(knScaled) && knScaled > 0.0)
        {
            requirePositive(contact.kn, "contact kn (for the ratio kt/kn)");
            const double ratio = contact.kt/contact.kn;
            contact.kn = knScaled*W/d;
            contact.kt = ratio*contact.kn;
        }
        requirePositive(contact.kn, "contact kn");
        return contact;
    }
};

} // namespace detail
} // namespace dda
