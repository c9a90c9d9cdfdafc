/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Class
    Foam::ddaFoam::bedCoupling

Description
    The one-way coupling of ddaPisoFoam: bed wall shear stress -> exposed
    grains -> drag and lift -> DDA sub-steps, once per fluid time step.

    constant/ddaProperties (besides the disc scene of discScene.H):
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
    }
    fluidForces { velocityModel ling; ... }  // optional (ddaDictionaries.H)
    \endverbatim

    Cyclic channels: when the streamwise ends of the mesh are a cyclic (or
    cyclicAMI) pair (meshPeriod.H), the disc scene is periodic along x with
    the mesh's length from its upstream end (discScene.H 'periodic'; an
    entry that differs is an error): discs leaving one end re-enter at the
    other, their contacts across the seam are found, and the bed coordinate
    is periodic (dda::Exposure::setPeriod), so bed faces near one end load
    the discs near the other. The bed tangent must then be +-x.

    Each fluid step, after the PISO correctors and turbulence->correct():
     1. shear: wallShearStress on the bed faces from turbulence->devReff()
        (bedShear.H, exactly the wallShearStress function object);
     2. exposure: the upper envelope of the discs along the bed normal
        (dda/Exposure.hpp), recomputed only when some disc is free;
     3. mapping: every rank adds its own bed faces to per-disc sums (face
        area shared out by the part of its span over each exposed width,
        dda::addBedFace), then the sums are reduced over the ranks
        (Pstream::listCombineGather/Scatter, plusEqOp): every rank holds the
        same bits;
     4. forces: per exposed disc with mapped shear tau_i (OpenFOAM's sign,
        the stress of the wall on the fluid), u* = sqrt(|tau_i|), flow
        direction along the bed tangent t with the sign of -tau_i.t; Ling
        drag along it and lift along the bed normal at the centre
        (dda::GrainFluidForces); every other disc's external load is zeroed;
     5. DDA: n sub-steps of deltaT/n, the loads held constant:
          explicit:         n = ceil(deltaT/stableStep) (its own stability
                            limit, safety factor included);
          energyConsistent: n = ceil(deltaT/(t_c/stepsPerContact)),
                            t_c = pi sqrt(m_eff/kn), m_eff = m_min/2 (the
                            contact time: accuracy, not stability, limits
                            the implicit scheme, physics.md);
          substeps N:       n = N (explicit: stopped if above the stable
                            step).
        No free disc: no DDA step at all.  The DDA advances identically on
        every rank; only the master writes.

    Output, per write time (master): the field wallShearStress, the discs
    (discScene.H) and <time>/grainForces.csv
        id,x,y,exposedWidth,tauX,tauY,tauZ,uStar,drag,lift,Fx,Fy
    for every exposed disc with bed faces over it, and <time>/bedShear.csv
        x,y,z,tauX,tauY,tauZ,area
    for every bed face (bedShear.H); every fluid step a row of
    postProcessing/ddaCoupling/<startTime>/coupling.dat.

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
#include "discScene.H"

#include "dda/Exposure.hpp"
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
        discScene scene_;
        bedShear shear_;
        dda::Exposure exposure_;
        std::unique_ptr<dda::GrainFluidForces> forces_;
        std::unique_ptr<bedMotion> motion_;

        substepRule rule_;
        label fixedSubsteps_;
        scalar stepsPerContact_;
        label maxSubsteps_;
        bool anyFree_;
        bool exposureCurrent_;

        //- This rank's bed faces: span along t [m] and area [m^2]
        scalarField faceS0_, faceS1_, faceArea_;

        //- Last mapping, per disc (identical on every rank)
        std::vector<double> sums_;
        std::vector<dda::ExposedGrain> grains_;
        std::vector<dda::GrainLoad> loads_;
        std::vector<double> tau_;   // 3 per grain
        label lastSubsteps_;

        //- Positions of the discs at the start of this run [m]
        std::vector<double> x0_, y0_;

        autoPtr<OFstream> log_;

        //- Wall-clock seconds of the parts of the last step, and totals
        using clock = std::chrono::steady_clock;
        clock::time_point lastExit_, meshStart_;
        scalar tFlow_, tShear_, tMap_, tDda_, tMesh_;
        scalar sumFlow_, sumShear_, sumMap_, sumDda_, sumMesh_;
        label nSteps_;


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
        void collectFaces();
        label substeps(scalar deltaT) const;
        void map();
        void writeGrainForces() const;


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

        //- moveBed yes
        bool moveBed() const { return bool(motion_); }

        //- moveBed: the bed patches' pointDisplacement from the envelope of
        //  the discs now (call before moveMesh)
        void setBedDisplacement();

        //- moveBed: moves mesh with its motion solver, checked (bedMotion.H)
        void moveMesh(dynamicFvMesh& mesh);

        const bedShear& shear() const { return shear_; }
        const discScene& scene() const { return scene_; }
        const dda::Exposure& exposure() const { return exposure_; }
        label lastSubsteps() const { return lastSubsteps_; }
};

} // End namespace ddaFoam
} // End namespace Foam

#endif

// ************************************************************************* //
