/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
\*---------------------------------------------------------------------------*/

#include "progressLine.H"
#include "ddaFormat.H"

#include "error.H"
#include "messageStream.H"
#include "Pstream.H"

#include <algorithm>
#include <cmath>
#include <cstdlib>

// * * * * * * * * * * * * * * * * Constructors  * * * * * * * * * * * * * //

Foam::ddaFoam::progressLine::progressLine
(
    const std::string& counter,
    double first,
    double last,
    const std::string& unit
)
:
    counter_(counter),
    unit_(unit),
    first_(first),
    last_(last),
    interval_(interval()),
    start_(clock::now()),
    lastLine_(start_)
{}


// * * * * * * * * * * * * * * * Member Functions  * * * * * * * * * * * * //

double Foam::ddaFoam::progressLine::interval()
{
    const char* env = std::getenv("DDAFOAM_PROGRESS_INTERVAL");
    if (!env || !*env) return 5;
    char* end = nullptr;
    const double s = std::strtod(env, &end);
    if (*end != '\0' || !(s >= 0) || !std::isfinite(s))
    {
        FatalErrorInFunction
            << "The environment variable DDAFOAM_PROGRESS_INTERVAL (seconds"
            << " between progress lines) must be a number >= 0, found '"
            << env << "'" << exit(FatalError);
    }
    return s;
}


double Foam::ddaFoam::progressLine::elapsed() const
{
    return std::chrono::duration<double>(clock::now() - start_).count();
}


double Foam::ddaFoam::progressLine::sinceLastLine() const
{
    return std::chrono::duration<double>(clock::now() - lastLine_).count();
}


bool Foam::ddaFoam::progressLine::due() const
{
    return sinceLastLine() >= interval_;
}


std::string Foam::ddaFoam::progressLine::line
(
    double i,
    const std::string& details
)
{
    lastLine_ = clock::now();
    const double t = std::chrono::duration<double>(lastLine_ - start_).count();
    const double span = last_ - first_;
    const double done = span > 0 ? std::min(std::max((i - first_)/span, 0.0), 1.0) : 1;
    // the end exactly: ETA 0, not a round-off remainder
    const bool atEnd = span > 0 ? !(last_ - i > 1e-9*span) : true;
    const double eta = atEnd ? 0 : (done > 0 ? t*(1 - done)/done : 0);
    std::string s = "progress: " + counter_ + format(" %.10g of %.10g", i, last_);
    if (!unit_.empty()) s += " " + unit_;
    s += format(" (%.1f %%)", 100*(atEnd ? 1 : done));
    if (!details.empty()) s += ", " + details;
    // nothing done yet: no rate to extrapolate from
    s += format(", elapsed %.1f s, ETA ", t);
    s += (done > 0 || atEnd) ? format("%.1f s", eta) : std::string("? s");
    return s;
}


bool Foam::ddaFoam::progressLine::update
(
    double i,
    const std::string& details,
    bool force
)
{
    if (!force && !due()) return false;
    const std::string s = line(i, details);
    Info<< s.c_str() << endl;
    return true;
}


// ************************************************************************* //
