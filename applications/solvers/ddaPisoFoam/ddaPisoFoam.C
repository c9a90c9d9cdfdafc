/*---------------------------------------------------------------------------*\
Application
    ddaPisoFoam

Group
    ddaFoam solvers

Description
    Transient incompressible flow over a sediment bed with pisoFoam's PISO
    algorithm and turbulence choices (laminar, RAS, LES).  The coupling to
    the DDA disc library (bed wall shear stress -> drag and lift on the
    exposed grains) is built on this loop; without it the solver is pisoFoam.

    pisoFoam's createFields.H, UEqn.H and pEqn.H are used unchanged from the
    OpenFOAM source tree (see Make/options).
\*---------------------------------------------------------------------------*/

#include "fvCFD.H"
#include "singlePhaseTransportModel.H"
#include "turbulentTransportModel.H"
#include "pisoControl.H"
#include "fvOptions.H"

// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //

int main(int argc, char *argv[])
{
    argList::addNote
    (
        "Transient incompressible flow over a sediment bed (PISO), the flow"
        " part of ddaFoam's coupled flow-grain solver."
    );

    #include "postProcess.H"
    #include "addCheckCaseOptions.H"
    #include "setRootCaseLists.H"
    #include "createTime.H"
    #include "createMesh.H"
    #include "createControl.H"
    #include "createFields.H"
    #include "initContinuityErrs.H"

    turbulence->validate();

    Info<< "\nStarting time loop\n" << endl;

    while (runTime.loop())
    {
        Info<< "Time = " << runTime.timeName() << nl << endl;

        #include "CourantNo.H"

        // Momentum predictor, then the PISO pressure correctors
        {
            #include "UEqn.H"

            while (piso.correct())
            {
                #include "pEqn.H"
            }
        }

        laminarTransport.correct();
        turbulence->correct();

        runTime.write();
        runTime.printExecutionTime(Info);
    }

    Info<< "End\n" << endl;

    return 0;
}

// ************************************************************************* //
