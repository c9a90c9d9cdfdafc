/*---------------------------------------------------------------------------*\
  ddaFoam: finite-volume sources
-------------------------------------------------------------------------------
Class
    Foam::fv::rampedMeanVelocityForce

Description
    OpenFOAM's meanVelocityForce with a target mean velocity that changes in
    time: Ubar(t) = Ubar scale(t), scale a Function1 of the run time (a
    table, a polynomial, ...), positive at every time the run reaches. A slow
    increase of the discharge is the way an experiment (and paper 7.2.2)
    finds the threshold of motion of a bed: one run per bed instead of one
    run per discharge.

    The direction of the flow is that of Ubar and does not change. At a given
    time the source is meanVelocityForce with Ubar(t): the pressure gradient
    is corrected every step so that the mean velocity over the cells is
    Ubar(t).

Usage
    \verbatim
    momentumSource
    {
        type            rampedMeanVelocityForce;
        libs            ("libddaFvOptions.so");
        active          yes;
        rampedMeanVelocityForceCoeffs
        {
            selectionMode   all;
            fields          (U);
            Ubar            (0.25 0 0);     // [m/s] times scale(t)
            scale           table ((0 1) (0.5 1) (1.5 1.4));
        }
    }
    \endverbatim

SourceFiles
    rampedMeanVelocityForce.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_rampedMeanVelocityForce_H
#define ddaFoam_rampedMeanVelocityForce_H

#include "meanVelocityForce.H"
#include "Function1.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace fv
{

class rampedMeanVelocityForce
:
    public meanVelocityForce
{
    // Private data

        //- Ubar as given (scale 1)
        vector Ubar0_;

        //- Factor on Ubar0_ at the run time
        autoPtr<Function1<scalar>> scale_;


    // Private Member Functions

        //- Sets Ubar_ to Ubar0_ scale(t) for the current time
        void setUbar();

        //- No copy construct
        rampedMeanVelocityForce(const rampedMeanVelocityForce&) = delete;

        //- No copy assignment
        void operator=(const rampedMeanVelocityForce&) = delete;


public:

    //- Runtime type information
    TypeName("rampedMeanVelocityForce");


    // Constructors

        rampedMeanVelocityForce
        (
            const word& sourceName,
            const word& modelType,
            const dictionary& dict,
            const fvMesh& mesh
        );


    // Member Functions

        //- The target mean velocity at the current time [m/s]
        vector Ubar() const;

        //- Correct the pressure gradient towards Ubar(t)
        virtual void correct(volVectorField& U);
};


// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

} // End namespace fv
} // End namespace Foam

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

#endif

// ************************************************************************* //
