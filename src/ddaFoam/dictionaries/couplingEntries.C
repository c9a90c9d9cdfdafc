/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Description
    The entries of ddaProperties' coupling { } (read by bedCoupling.C) and
    of its meshQuality { } (read by bedMotion.C). They sit here, in the
    mesh-free libddaFoam, and not next to their readers in
    libddaFoamCoupling: ddaPropertiesEntries() names them, and every
    application checks its ddaProperties against that one list.
\*---------------------------------------------------------------------------*/

#include "ddaDictionaries.H"

// * * * * * * * * * * * * * * * Global Functions  * * * * * * * * * * * * //

const Foam::ddaFoam::validEntries& Foam::ddaFoam::flightEntries()
{
    static const validEntries list
    (
        "flight",
        {
            {"liftOffHeight", "0.5", "-",
                "clearance above the bed envelope that puts a grain in"
                " flight, as a fraction of its diameter, > 0"},
            {"liftOffTime", "1e-3", "s",
                "time above liftOffHeight before the grain is in flight, >= 0"},
        }
    );
    return list;
}


const Foam::ddaFoam::validEntries& Foam::ddaFoam::couplingEntries()
{
    static const validEntries list
    (
        "coupling",
        {
            {"couple", mandatory, "", "on | off (off: the solver is pisoFoam)"},
            {"bedPatches", mandatory, "",
                "(names or regular expressions): the wall patches over the"
                " discs"},
            {"bedNormal", "-gravity/|gravity|", "-",
                "(nx ny): the bed normal, into the fluid"},
            {"substeps", mandatory, "",
                "auto | N: DDA steps per fluid step (N >= 1)"},
            {"stepsPerContact", "20", "-",
                "auto with energyConsistent: sub-steps per contact time"},
            {"maxSubsteps", "1000000", "", "auto: stop above this, >= 1"},
            {"discDecomposition", "replicated", "",
                "replicated | shared: with -parallel, every rank advances"
                " every disc, or the discs of its strip along x (explicit"
                " integrator, discs only)"},
            {"maxImbalance", "0.1", "-",
                "shared: new strip edges at a split when a strip's disc"
                " count departs from N/P by more than this fraction, > 0"},
            {"haloReach", "1", "-",
                "shared: how much further than d_max/2 a disc near a strip"
                " edge may move before a new split, in d_max (the halo is"
                " twice as much wider), >= 0"},
            // moveBed's entries, read by bedMotion.C
            {"moveBed", "no", "", "yes: the bed patches follow the discs"},
            {"smoothingWidth", "the largest diameter", "m",
                "moveBed: width of the envelope's running mean, >= 0"},
            {"maxBedStep", "0", "m",
                "moveBed: most a bed point moves in one fluid step; 0: no"
                " limit"},
            {"meshQuality", "the defaults below", "",
                "moveBed: the cells' check before each motion",
                &meshQualityEntries()},
            {"fluxGates", "the two ends of the bed", "m",
                "(s1 s2 ...): bed coordinates of the sediment-flux gates,"
                " strictly increasing, within the bed"},
            {"flight", "the defaults below", "",
                "the rule that puts a grain in flight and lands it",
                &flightEntries()},
        }
    );
    return list;
}


const Foam::ddaFoam::validEntries& Foam::ddaFoam::meshQualityEntries()
{
    static const validEntries list
    (
        "meshQuality",
        {
            {"minVolumeRatio", "0.1", "-",
                "smallest cell volume / its volume at the start, in (0, 1)"},
            {"maxNonOrthogonality", "75", "deg",
                "largest non-orthogonality of the internal faces, in (0, 90)"},
        }
    );
    return list;
}


// ************************************************************************* //
