/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Class
    Foam::ddaFoam::bedCoupling

Description
    The one-way coupling of ddaPisoFoam: bed wall shear stress -> exposed
    grains of the bed -> drag and lift; fluid velocity at the centres of the
    grains in flight -> Schiller-Naumann drag; DDA sub-steps, once per fluid
    time step.

    constant/ddaProperties (besides the disc scene of bodyScene.H):
    \verbatim
    fluid       { rho 1000; nu 1e-6; }  // mandatory here; nu must be the flow's
    coupling
    {
        couple          on;         // on | off (off: the solver is pisoFoam)
        bedPatches      (bed);      // wall patches (names or regexps)
        bedNormal       (0 1);      // optional, into the fluid;
                                    // default -gravity/|gravity|
        substeps        auto;       // auto | N: DDA steps per fluid step
        moveBed         no;         // yes: bed patch follows the discs
                                    // (bedMotion.H)
        stepsPerContact 20;         // auto + energyConsistent [-]
        maxSubsteps     1000000;    // auto: stop above this [-]
        discDecomposition replicated; // -parallel: replicated | shared
        maxImbalance    0.1;        // shared: new strip edges above this [-]
        haloReach       1;          // shared: reach past d_max/2 near an edge / d_max [-]
        flight                      // optional: grains in flight
        {
            liftOffHeight   0.5;    // clearance above the bed / d [-], > 0
            liftOffTime     1e-3;   // time above it before lift-off [s]
        }
    }
    fluidForces { velocityModel ling; ... }  // optional (ddaDictionaries.H)
    \endverbatim

    Polygons: the scene's 'polygons' (bodyScene.H) are grains like the discs:
    the per-grain stages run over the bodies of dda/BedBodies.hpp (discs,
    then polygons; a polygon's diameter is d_eq = sqrt(4 A/pi), the d of the
    prescribed-shear polygon threshold), a polygon's outline in the envelope
    is its upper chain (dda/Exposure.hpp), and it is always a grain of the
    bed (the flight rule and the sediment flux are the discs'). Refused with
    polygons: moveBed yes (the bed follows the discs), a cyclic channel (the
    polygon contacts have no periodic images).

    Cyclic channels: when the streamwise ends of the mesh are a cyclic (or
    cyclicAMI) pair (meshPeriod.H), the disc scene is periodic along x with
    the mesh's length from its upstream end (bodyScene.H 'periodic'; an
    entry that differs is an error): discs leaving one end re-enter at the
    other, their contacts across the seam are found, and the bed coordinate
    is periodic (dda::Exposure::setPeriod), so bed faces near one end load
    the discs near the other. The bed tangent must then be +-x.

    Each fluid step, after the PISO correctors and turbulence->correct():
     1. shear: wallShearStress on the bed faces from turbulence->devReff()
        (bedShear.H, exactly the wallShearStress function object);
     2. exposure: the upper envelope of the grains of the bed (the discs
        not in flight, dda/BedMembership.hpp) along the bed normal
        (dda/Exposure.hpp), recomputed only when some disc is free;
     3. mapping: every rank adds its own bed faces to per-disc sums (face
        area shared out by the part of its span over each exposed width,
        dda::addBedFace), then the sums of the bodies that own a part of
        the envelope (the others' are zero everywhere) are reduced over the
        ranks (Pstream::listCombineGather/Scatter, plusEqOp): every rank
        holds the same bits;
     4. forces: per exposed disc with mapped shear tau_i (OpenFOAM's sign,
        the stress of the wall on the fluid), u* = sqrt(|tau_i|), flow
        direction along the bed tangent t with the sign of -tau_i.t; Ling
        drag along it and lift along the bed normal at the centre
        (dda::GrainFluidForces); every other disc's external load is zeroed;
        the grains in flight: the fluid velocity at the centre
        (interpolationCellPoint of U on the mid-plane z of the 2D mesh; the
        rank that holds the cell interpolates, a sum over the ranks of value
        and found-count gives every rank the same bits), Schiller-Naumann
        drag on the slip (dda::FlightDrag), re-evaluated before every
        sub-step from the disc's velocity then; a grain in flight outside
        every cell is reported once and gets gravity and buoyancy only;
     5. DDA: n sub-steps of deltaT/n, the loads held constant:
          explicit:         n = ceil(deltaT/stableStep) (its own stability
                            limit, safety factor included);
          energyConsistent: n = ceil(deltaT/(t_c/stepsPerContact)),
                            t_c = pi sqrt(m_eff/kn), m_eff = m_min/2 (the
                            contact time: accuracy, not stability, limits
                            the implicit scheme, physics.md);
          substeps N:       n = N (explicit: stopped if above the stable
                            step).
        No free disc: no DDA step at all.  discDecomposition replicated
        (default): the DDA advances identically on every rank;
        discDecomposition shared: every rank keeps and advances the discs
        of its strip along x, and the whole scene's discs (not their
        contacts) are gathered on every rank after the sub-steps; the
        flight rule reads the discs that touch, the master the contacts at
        write times (discDecomposition.H); the drag of a grain in flight is
        evaluated on its owner only and gathered to the master for
        flightForces.csv. Only the master writes.
     6. the flight rule (dda::BedMembership) on the discs at the new time.

    Output, per write time (master): the field wallShearStress, the discs
    (bodyScene.H) and <time>/grainForces.csv
        id,x,y,exposedWidth,tauX,tauY,tauZ,uStar,drag,lift,Fx,Fy
    for every exposed grain with bed faces over it (id: the body index),
    <time>/bedShear.csv
        x,y,z,tauX,tauY,tauZ,area
    for every bed face (bedShear.H), <time>/flightForces.csv
        id,x,y,vx,vy,Ux,Uy,Uz,found,clearance,Rep,Cd,Fx,Fy
    for every grain in flight (its last sub-step's drag), and
    <time>/flightState.csv (id,inFlight,timeAbove of every disc: read back
    on a restart); every fluid step a row of
    postProcessing/ddaCoupling/<startTime>/coupling.dat and one of
    sedimentFlux.dat (sedimentFlux.H: fluxGates, grains that left the domain).

SourceFiles
    bedCoupling.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_bedCoupling_H
#define ddaFoam_bedCoupling_H

#include "fvMesh.H"
#include "volFields.H"
#include "autoPtr.H"
#include "OFstream.H"

#include "bedShear.H"
#include "bedMotion.H"
#include "bodyScene.H"
#include "sedimentFlux.H"
#include "discDecomposition.H"

#include "dda/BedMembership.hpp"
#include "dda/Exposure.hpp"
#include "dda/FlightDrag.hpp"
#include "dda/GrainFluidForces.hpp"

#include <chrono>
#include <memory>
#include <optional>
#include <utility>
#include <vector>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{

class bedCoupling
{
public:

    //- How the number of sub-steps is chosen
    enum class substepRule { automatic, fixed };


private:

    // Private data

        const fvMesh& mesh_;
        //- The mesh's period (meshPeriod.H) and the words naming its source;
        //  imposed on the disc scene
        const std::pair<std::optional<dda::Period>, string> meshPeriod_;
        bodyScene scene_;
        bedShear shear_;
        dda::Exposure exposure_;
        std::unique_ptr<dda::GrainFluidForces> forces_;
        std::unique_ptr<bedMotion> motion_;
        std::unique_ptr<sedimentFlux> flux_;
        //- discDecomposition shared on several ranks: the ranks share the
        //  DDA sub-steps (discDecomposition.H)
        std::unique_ptr<discDecomposition> decomposition_;

        //- Which discs are in flight, and their drag
        dda::BedMembership membership_;
        std::unique_ptr<dda::FlightDrag> flightDrag_;

        //- Per disc: fluid velocity at the centre (3 each) and whether a
        //  cell holds it, for the grains in flight of this step; the last
        //  sub-step's drag; whether it was reported outside the mesh
        std::vector<double> flightU_;
        std::vector<char> flightFound_;
        std::vector<dda::FlightLoad> flightLoads_;
        std::vector<char> reportedOutside_;

        //- Per disc: the cell of this rank that held its centre last (-1:
        //  none), where the search starts
        std::vector<label> seedCell_;

        //- Mid-plane of the 2D mesh [m]
        scalar zMid_;

        substepRule rule_;
        label fixedSubsteps_;
        scalar stepsPerContact_;
        label maxSubsteps_;
        bool anyFree_;
        bool exposureCurrent_;

        //- This rank's bed faces: span along t [m] and area [m^2]
        scalarField faceS0_, faceS1_, faceArea_;

        //- The bed mask over the bodies (discs, then polygons:
        //  dda/BedBodies.hpp) when the scene has polygons
        std::vector<char> bodyInBed_;

        //- Last mapping, per body (identical on every rank)
        std::vector<double> sums_;
        std::vector<dda::ExposedGrain> grains_;
        std::vector<dda::GrainLoad> loads_;

        //- discDecomposition shared: per disc of the scene, its index in
        //  grains_ (-1: none), and the discs given one
        std::vector<label> grainOf_;
        std::vector<std::size_t> loadedGrains_;
        std::vector<double> tau_;   // 3 per grain
        label lastSubsteps_;

        //- The scene's steps at the last progress line
        label stepsAtProgress_ = 0;

        //- Positions of the bodies at the start of this run [m]
        std::vector<double> x0_, y0_;

        autoPtr<OFstream> log_;

        //- Wall-clock seconds of the parts of the last step, and totals
        using clock = std::chrono::steady_clock;
        clock::time_point lastExit_, meshStart_;
        scalar tFlow_, tShear_, tMap_, tDda_, tMesh_;
        scalar sumFlow_, sumShear_, sumMap_, sumDda_, sumMesh_;
        label nSteps_;

        //- This rank's CPU seconds of the coupling's parts over the run
        //  (the summary's per-rank line): what the ranks share and what
        //  each rank does over the whole scene
        enum cpuPart
        {
            cpuShear, cpuExposure, cpuMapping, cpuForces, cpuFlightFlow,
            cpuAdvance, cpuRule, cpuFlux, cpuParts
        };
        scalar cpu_[cpuParts] = {};


    // Private Member Functions

        void readSettings(const dictionary& dict);

        //- The mesh's period along x when its streamwise ends are a cyclic
        //  pair (logged), with the words naming it
        static std::pair<std::optional<dda::Period>, string>
        periodOfMesh(const fvMesh& mesh);

        //- A periodic scene: the bed coordinate is periodic too (the bed
        //  tangent is along x, validate)
        void setBedPeriod();

        //- substeps: 0 for auto, N >= 1; FatalIOError otherwise
        static label readSubsteps(const dictionary& couplingDict);

        //- Checks the coupling's entries of ddaProperties (and the flow's
        //  viscosity nuFlow against fluid.nu, and a bed normal to x in a
        //  periodic scene) before anything is built or written; returns the
        //  DDA step the explicit integrator must accept (deltaT/N for
        //  'substeps N', 0 for auto)
        static scalar validate
        (
            const fvMesh& mesh,
            const scalar nuFlow,
            const bool meshIsPeriodic
        );
        //- Every bed patch faces the grains (its faces' mean outward
        //  normal against bedNormal: a lid's is along it) and has a grain
        //  (disc or polygon) of the start state under it; FatalIOError on
        //  entry bedPatches
        //  otherwise (called by validate, before the scene writes)
        static void checkBedPatches
        (
            const fvMesh& mesh,
            const labelList& bed,
            const dictionary& props
        );


        //- coupling { flight { ... } }, checked (FatalIOError)
        static dda::FlightSettings readFlightSettings
        (
            const dictionary& couplingDict
        );

        //- The flight state of a restart (<startTime>/flightState.csv) or,
        //  without one, the rule applied to the discs at the start
        void startFlightState();
        void writeFlightState() const;

        //- Fluid velocity at the centres of the grains in flight
        void sampleFlow();

        //- discDecomposition shared: at[k], the centre of the grain in
        //  flight flying[k], from its owner (collective)
        void flightPositions
        (
            const std::vector<label>& flying,
            std::vector<point>& at
        ) const;

        //- The cell of this rank that holds p, or -1: a walk over face
        //  neighbours from seed (the nearest centre first), the mesh's
        //  octree only when the walk stalls inside this rank's bounding
        //  box; seed is set to the cell found
        label findCell(const point& p, const boundBox& rankBox, label& seed)
            const;

        //- Drag on the grains in flight from their velocity now (one
        //  sub-step of length h)
        void applyFlightDrag(scalar h);

        //- Which bodies make the envelope: the discs of the bed (the
        //  flight rule's), and every polygon
        const std::vector<char>& bodiesInBed();

        void collectFaces();
        label substeps(scalar deltaT) const;
        void map();

        //- discDecomposition shared, once split: this rank's World (owned
        //  + halo discs), from which the coupling reads its discs; else null
        const dda::World* heldPart() const
        {
            return decomposition_ ? decomposition_->heldWorld() : nullptr;
        }

        //- discDecomposition shared: the fluid loads (loads_ of grains_,
        //  zero for the other discs) on the discs this rank owns
        void setOwnedFluidLoads();

        //- The largest displacement of a free body since the start [m]
        //  (collective in a shared scene: each rank its owned discs)
        scalar largestDisplacement() const;
        void writeGrainForces() const;
        //- discDecomposition shared: the drag of the discs in flight from
        //  their owners to the master (collective), before it writes them
        void gatherFlightLoads();

        void writeFlightForces() const;


public:

    //- Builds the coupling when constant/ddaProperties exists and says
    //  coupling { couple on; }; otherwise an empty pointer (nothing built,
    //  the solver is pisoFoam). nuFlow: the flow's kinematic viscosity
    //  (volume average), which must be fluid { nu; } to 1e-9 relative.
    static autoPtr<bedCoupling> New(const fvMesh& mesh, const scalar nuFlow);

    //- From the case's constant/ddaProperties; every entry is checked
    //  before any output
    bedCoupling(const fvMesh& mesh, const scalar nuFlow);


    // Member Functions

        //- One fluid step done (the flow is at the new time): shear,
        //  exposure, mapping, forces, DDA sub-steps to runTime's time
        void update(const volSymmTensorField& devReff);

        //- At write times (the field is written with the others)
        void write();

        //- The end-of-run lines
        void summary() const;

        //- The coupling's part of a progress line: sub-steps of the last
        //  fluid step and free-body steps per second over the seconds
        //  since the call before ("disc-steps/s"; "body-steps/s" with
        //  polygons)
        std::string progress(const scalar seconds);

        //- moveBed yes
        bool moveBed() const { return bool(motion_); }

        //- moveBed: the bed patches' pointDisplacement from the envelope of
        //  the discs now (call before moveMesh)
        void setBedDisplacement();

        //- moveBed: moves mesh with its motion solver, checked (bedMotion.H)
        void moveMesh(dynamicFvMesh& mesh);

        const bedShear& shear() const { return shear_; }
        const bodyScene& scene() const { return scene_; }
        const dda::Exposure& exposure() const { return exposure_; }
        const dda::BedMembership& membership() const { return membership_; }
        label lastSubsteps() const { return lastSubsteps_; }
};

} // End namespace ddaFoam
} // End namespace Foam

#endif

// ************************************************************************* //
