/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Class
    Foam::ddaFoam::sedimentFlux

Description
    The sediment flux of ddaPisoFoam's discs through gates across the bed,
    and the grains that leave the domain, one row per fluid step.

    constant/ddaProperties:
    \verbatim
    coupling
    {
        fluxGates   (0.01 0.02);    // optional [m], along the bed tangent t,
                                    // strictly increasing, on the bed;
                                    // default: the two ends of the bed
    }
    \endverbatim

    A gate at s = g is the line across the bed where a point's bed
    coordinate s = p.t (bedCoupling.H, dda/Exposure.hpp) is g. The bed spans
    s from the lowest to the highest bed coordinate of the points of the bed
    patches' faces (all ranks). Each fluid step, from every free disc's centre
    at the start and at the end of the step's DDA sub-steps
    (dda/FluxGates.hpp):
      - the net signed crossings c of each gate (+1 downstream, -1 upstream;
        a disc that crosses a gate and comes back within the step counts 0:
        the net sign from its start and end positions);
      - q_g = sum_i c_i A_i / deltaT [m^2/s], A_i = pi d_i^2/4: the grain
        volume per unit width. The discs are 2D, so a disc's volume per unit
        width is its area whatever particleShape says; the library's own
        Disc::volume is pi d^3/6 [m^3] per grain for particleShape sphere and
        pi d^2/4 [m^2 per metre of depth] for cylinder (ParticleShape.hpp),
        so q_g is the cylinder reading's volume flux in both cases.
    A free disc has left the domain when its centre is below the floor, the
    lowest height h = p.n of the mesh points, of the discs' bottoms
    (h_i - r_i) at the start and of the walls' ends, or beyond an end of the
    bed (not on a periodic bed). It is reported once (a Warning naming the
    disc), counted in leftDomain, and its motion outside counts for no gate
    (a step counts when the disc is in the domain at its start or its end:
    the step of leaving and the step of coming back count). One that comes
    back is reported and counted in returned. Discs already out at the start
    are reported and counted in neither.

    Output (master): postProcessing/ddaCoupling/<startTime>/sedimentFlux.dat,
    flushed every step:
        time deltaT q_<g1> .. q_<gn> N_<g1> .. N_<gn> leftDomain returned
    N_<g>: the net number of grains across gate g since the start of the
    run; leftDomain, returned: counts since the start of the run. A gate's
    name is its position in metres, the shortest text that reads back as it
    (q_0.005). q with 17 significant digits: sum(q_g deltaT) over the rows
    is the area across the gate to round-off.

SourceFiles
    sedimentFlux.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_sedimentFlux_H
#define ddaFoam_sedimentFlux_H

#include "fvMesh.H"
#include "autoPtr.H"
#include "OFstream.H"

#include "dda/Exposure.hpp"
#include "dda/FluxGates.hpp"
#include "dda/World.hpp"

#include <functional>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{

class sedimentFlux
{
    // Private data

        const fvMesh& mesh_;

        //- Bed tangent t and normal n
        scalar tx_, ty_, nx_, ny_;

        dda::FluxDomain domain_;
        dda::FluxGates gates_;

        //- Per disc: centre's s at the end of the last step, out of the
        //  domain then
        std::vector<double> s_;
        std::vector<char> out_;

        //- Per gate: this step's signed area [m^2], net count since the start
        std::vector<double> area_;
        std::vector<long> net_;

        //- Shared scene: per disc, the rank that counted it at the last
        //  call (-1: none yet); s_, out_ are current for the discs this
        //  rank counted
        std::vector<int> counter_;

        label leftDomain_;
        label returned_;

        autoPtr<OFstream> file_;


    // Private Member Functions

        //- The gates as column names: the shortest text that reads back as
        //  the gate
        wordList gateNames() const;

        void openFile(const label nOutAtStart);

        //- Free disc i's step from s0 (out of the domain then: out0) to its
        //  centre at (x, y) now, diameter d, in disc order: the gates' sums,
        //  the exit and return counts and warnings; its s, out now into
        //  s_, out_
        void count
        (
            label i,
            double s0,
            bool out0,
            double x,
            double y,
            double d,
            scalar time
        );

        //- Whether count would change a sum or a count: a step from s0
        //  (out of the domain: out0) to s (out)
        bool counts(double s0, bool out0, double s, bool out) const;

        //- The step's row of the file (master)
        void writeRow(const scalar time, const scalar deltaT);


public:

    //- Checks fluxGates (ddaProperties: for bedNormal and gravity) before
    //  any output; every rank takes part
    static void checkEntries
    (
        const fvMesh& mesh,
        const labelList& bedPatches,
        const dictionary& ddaProperties
    );

    //- frame: the bed normal and tangent; world: the discs at the start of
    //  the run; period: of a periodic bed along t [m], 0 for none
    sedimentFlux
    (
        const fvMesh& mesh,
        const labelList& bedPatches,
        const dictionary& couplingDict,
        const dda::Exposure& frame,
        const dda::World& world,
        const scalar period
    );


    // Member Functions

        //- After a fluid step's sub-steps (world at the new time): crossings,
        //  exits and returns since the last call, one row of the file
        void update
        (
            const dda::World& world,
            const scalar time,
            const scalar deltaT
        );

        //- update for a scene shared over the ranks (collective): each
        //  rank counts the discs it owns (owner(i) == this rank) from mine,
        //  its World holding them (global ids ids, halo discs skipped); the
        //  previous position of a disc whose owner changed since the last
        //  call comes from its last counter, and the few discs that crossed
        //  a gate, left or came back are gathered on every rank and added
        //  in disc order, the sums of the whole scene's update to the bit
        void update
        (
            const dda::World& mine,
            const std::vector<int>& ids,
            const std::function<int(std::size_t)>& owner,
            const scalar time,
            const scalar deltaT
        );

        const dda::FluxGates& gates() const { return gates_; }
        const dda::FluxDomain& domain() const { return domain_; }
        label leftDomain() const { return leftDomain_; }
        label returned() const { return returned_; }
};

} // End namespace ddaFoam
} // End namespace Foam

#endif

// ************************************************************************* //
