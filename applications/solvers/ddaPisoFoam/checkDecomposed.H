/*---------------------------------------------------------------------------*\
  ddaFoam: the OpenFOAM adapter of the DDA library (src/dda)
-------------------------------------------------------------------------------
Description
    Included first in main(), before the argList: a '-parallel' run of a
    case that was never decomposed would otherwise stop inside the argList
    with "cannot open case directory processor0", which does not say what
    to do.  This stops it, on rank 0 only, with the step that is missing.
    Distributed roots (-roots) are left to the argList.

\*---------------------------------------------------------------------------*/

{
    const word solverName(fileName(argv[0]).name());
    bool parallelRun = false, distributed = false;
    fileName caseDir(".");
    for (int argi = 1; argi < argc; ++argi)
    {
        const std::string arg(argv[argi]);
        if (arg == "-parallel") parallelRun = true;
        else if (arg == "-roots") distributed = true;
        else if (arg == "-case" && argi + 1 < argc) caseDir = argv[++argi];
    }
    bool decomposed = false;
    if (parallelRun && !distributed && isDir(caseDir/"system"))
    {
        // uncollated processor0/ or collated processors<N>/
        for (const fileName& dir : readDir(caseDir, fileName::DIRECTORY))
        {
            decomposed = decomposed || dir.startsWith("processor");
        }
        if (!decomposed)
        {
            const char* rank = ::getenv("OMPI_COMM_WORLD_RANK");
            if (!rank || std::string(rank) == "0")
            {
                std::cerr
                    << "\n--> FOAM FATAL ERROR:\n"
                    << solverName << " -parallel: the case "
                    << (caseDir == "." ? cwd() : caseDir)
                    << " is not decomposed (no processor0 folder).\n"
                    << "    Decompose it first: decomposePar (system/"
                    << "decomposeParDict: numberOfSubdomains N; method scotch;"
                    << " or simple, hierarchical, metis), then\n"
                    << "    mpirun -np N " << solverName << " -parallel\n\n";
            }
            return 1;
        }
    }
}

// ************************************************************************* //
