#pragma once
// The energy budget as a whitespace-separated table, one line a step
// (postProcessing/dda/0/energy.dat). Columns, named in a '#' header:
//   time kinetic gravitational elasticNormal elasticTangential dissipatedFriction
//   dissipatedDamping externalWork total largestOverlapRatio newtonIterations residual
// Energies [J] (cylinder [J/m]), time [s], largestOverlapRatio = max -g_N/d [-].

#include <cstdio>
#include <string>

namespace dda {

class World;
struct StepReport;

class EnergyLog
{
public:
    //! Opens path; append = true continues an existing file (restart) without a new header.
    //! Throws dda::Error when the file cannot be opened.
    EnergyLog(const std::string& path, bool append = false);
    ~EnergyLog();
    EnergyLog(const EnergyLog&) = delete;
    EnergyLog& operator=(const EnergyLog&) = delete;

    //! One line for the world's current state and the report of the step that led to it.
    void write(const World& world, const StepReport& report);

    //! The lines written so far onto the disk (before a stop that may not close the file,
    //! e.g. an MPI abort). Throws dda::Error when the write fails.
    void flush();

    //! The header line (without newline), e.g. for other writers.
    static const char* header();

private:
    std::FILE* file_ = nullptr;
    std::string path_;
};

} // namespace dda
