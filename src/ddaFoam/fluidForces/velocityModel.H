/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Class
    Foam::ddaFoam::velocityModel

Description
    The mean-velocity law that gives the fluid velocity and shear rate at
    a grain's centre, and the drag and lift they give (dda/VelocityLaw.hpp),
    by run-time selection:
    \verbatim
    fluidForces     { velocityModel ling; }   // ling | spalding; default ling
    \endverbatim
    The types are those of the constructor table: the library's laws (ling,
    spalding: libraryVelocityModel) and any a case's libs (...) adds. An
    unknown type stops the run with OpenFOAM's list of the valid ones.

    A law of one's own, in a library a case loads with libs (...) in
    system/controlDict (tests/userModels builds one):
    \verbatim
        class myLaw : public dda::VelocityLaw { ... };   // name(), forces()

        class myVelocityModel : public ddaFoam::velocityModel
        {
        public:
            TypeName("myLaw");
            explicit myVelocityModel(const dictionary&) {}
            void apply(dda::FluidForceSettings& s) const override
            {
                s.velocityLaw = std::make_shared<myLaw>();
            }
        };
        addToRunTimeSelectionTable(velocityModel, myVelocityModel, dictionary);
    \endverbatim

SourceFiles
    velocityModel.C

\*---------------------------------------------------------------------------*/

#ifndef ddaFoam_velocityModel_H
#define ddaFoam_velocityModel_H

#include "autoPtr.H"
#include "dictionary.H"
#include "typeInfo.H"

#include "modelSelection.H"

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

    //- The table, New() (the type named by the dictionary, the library's
    //- default when absent) and choices() ("a | b | c")
    declareModelSelection(velocityModel, fluidForces);

    velocityModel() = default;

    virtual ~velocityModel() = default;

    //- Sets the law in the library's settings
    virtual void apply(dda::FluidForceSettings& settings) const = 0;
};


//- The library's laws, one class under each of their names (ling: the
//- paper's switch between the laminar and the rough-bed log law at
//- Re* = laminarLimit; spalding: Spalding's law of the wall, continuous
//- in u*): sets dda::FluidForceSettings::velocityModel
class libraryVelocityModel : public velocityModel
{
    dda::VelocityModel model_;

public:
    TypeName("libraryVelocityModel");
    explicit libraryVelocityModel(const dictionary& fluidForces);
    void apply(dda::FluidForceSettings& settings) const override;
};

} // End namespace ddaFoam
} // End namespace Foam

#endif

// ************************************************************************* //
