/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Class
    Foam::ddaFoam::progressLine

Description
    The progress lines of the long runs (ddaSolver, ddaPisoFoam, the
    threshold sweeps, createLandform's settling), one format for all:
    \verbatim
    progress: <counter> <i> of <N>[ <unit>] (<percent> %)[, <details>], elapsed <E> s, ETA <R> s
    \endverbatim
    for example
    \verbatim
    progress: time 0.05 of 0.2 s (25.0 %), 5.7e+06 disc-steps/s, elapsed 1.2 s, ETA 3.6 s
    progress: point 3 of 12 (25.0 %), alpha 20 d 0.001, elapsed 12.3 s, ETA 36.9 s
    \endverbatim
    i and N are the counter now and at the end (a run's time and endTime,
    points or steps done and their total); percent = 100 (i - i0)/(N - i0)
    with i0 the counter's start (the start time of a restarted run);
    elapsed is the wall-clock time since the progressLine was made, ETA the
    linear extrapolation elapsed (N - i)/(i - i0), 0 at the end and "?"
    while nothing is done yet. <details> never contains ", elapsed".
    elapsed and ETA are printed to 0.1 s.

    A run calls update() as often as it likes: a line is printed when at
    least interval() seconds of wall clock have passed since the last one
    (and always when forced, e.g. for the last step or each sweep point),
    so a log gets at most one line per interval. interval() is 5 s, or the
    environment variable DDAFOAM_PROGRESS_INTERVAL [s] (>= 0; 0: every
    call, for short test runs).

SourceFiles
    progressLine.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_progressLine_H
#define ddaFoam_progressLine_H

#include <chrono>
#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{

class progressLine
{
    using clock = std::chrono::steady_clock;

    // Private data

        std::string counter_;
        std::string unit_;
        double first_, last_;
        double interval_;
        clock::time_point start_, lastLine_;


public:

    //- counter: "time", "point", "step"; it runs from first to last
    //  (last > first); unit: printed after N ("s" for a time), or empty
    progressLine
    (
        const std::string& counter,
        double first,
        double last,
        const std::string& unit = ""
    );

    //- 5 s, or DDAFOAM_PROGRESS_INTERVAL (FatalError when not a number
    //  >= 0)
    static double interval();

    //- Wall-clock seconds since construction
    double elapsed() const;

    //- Wall-clock seconds since the last line (construction if none)
    double sinceLastLine() const;

    //- A line is due: interval() passed since the last one
    bool due() const;

    //- The line for counter value i (no newline), for a caller that
    //  prints it itself (e.g. from a thread, under its lock); counts as
    //  the last line for due()
    std::string line(double i, const std::string& details = "");

    //- Prints the line to Info (master) when due or forced; true if
    //  printed
    bool update(double i, const std::string& details = "", bool force = false);
};

} // End namespace ddaFoam
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
