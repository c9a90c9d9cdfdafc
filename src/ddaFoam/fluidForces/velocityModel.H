/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Class
    Foam::ddaFoam::velocityModel

Description
    The mean-velocity profile that gives the fluid velocity and shear rate at
    a grain's centre (dda/LingFluidForces.hpp), by run-time selection:
    \verbatim
    fluidForces     { velocityModel ling; }   // ling | spalding; default ling
    \endverbatim
    The types are those of the constructor table (ling, spalding and any a
    case's libs (...) adds); each sets the library's choice in
    dda::FluidForceSettings. An unknown type stops the run with OpenFOAM's
    list of the valid ones. A law the library does not have needs its class
    in src/dda first: the types choose among the library's laws.

SourceFiles
    velocityModel.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_velocityModel_H
#define ddaFoam_velocityModel_H

#include "autoPtr.H"
#include "dictionary.H"
#include "runTimeSelectionTables.H"
#include "typeInfo.H"
#include "wordList.H"

#include "dda/LingFluidForces.hpp"

#include <string>

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

namespace Foam
{
namespace ddaFoam
{

class velocityModel
{
public:

    //- Runtime type information
    TypeName("velocityModel");

    declareRunTimeSelectionTable
    (
        autoPtr,
        velocityModel,
        dictionary,
        (const dictionary& fluidForces),
        (fluidForces)
    );

    velocityModel() = default;

    //- The model of 'velocityModel <type>;' of fluidForces (the library's
    //- default when absent)
    static autoPtr<velocityModel> New(const dictionary& fluidForces);

    virtual ~velocityModel() = default;

    //- The types of the table, sorted, as "a | b"
    static std::string choices();

    //- Sets the choice in the library's settings
    virtual void apply(dda::FluidForceSettings& settings) const = 0;
};


//- velocityModel ling: the paper's switch between the laminar and the
//- rough-bed log law at Re* = laminarLimit
class lingVelocityModel : public velocityModel
{
public:
    TypeName("ling");
    explicit lingVelocityModel(const dictionary&) {}
    void apply(dda::FluidForceSettings& settings) const override
    {
        settings.velocityModel = dda::VelocityModel::lingSwitch;
    }
};


//- velocityModel spalding: Spalding's law of the wall, continuous in u*
class spaldingVelocityModel : public velocityModel
{
public:
    TypeName("spalding");
    explicit spaldingVelocityModel(const dictionary&) {}
    void apply(dda::FluidForceSettings& settings) const override
    {
        settings.velocityModel = dda::VelocityModel::spalding;
    }
};

} // End namespace ddaFoam
} // End namespace Foam

#endif

// ************************************************************************* //
