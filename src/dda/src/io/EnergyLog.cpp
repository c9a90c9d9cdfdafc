#include "dda/EnergyLog.hpp"
#include "dda/Error.hpp"
#include "dda/Integrator.hpp"
#include "dda/World.hpp"

namespace dda {

const char* EnergyLog::header()
{
    return "# time kinetic gravitational elasticNormal elasticTangential dissipatedFriction "
           "dissipatedDamping externalWork total largestOverlapRatio newtonIterations residual";
}

EnergyLog::EnergyLog(const std::string& path, bool append)
:
    path_(path)
{
    bool fresh = true;
    if (append)
    {
        if (std::FILE* probe = std::fopen(path.c_str(), "r"))
        {
            fresh = std::fgetc(probe) == EOF;
            std::fclose(probe);
        }
    }
    file_ = std::fopen(path.c_str(), append ? "a" : "w");
    if (!file_) throw Error("dda::EnergyLog: cannot open " + path);
    if (fresh) std::fprintf(file_, "%s\n", header());
}

EnergyLog::~EnergyLog()
{
    if (file_) std::fclose(file_);
}

void EnergyLog::write(const World& w, const StepReport& report)
{
    const EnergyBudget& e = w.energy;
    std::fprintf(file_, "%.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.12g %.6g %d %.3g\n",
                 w.time, e.kinetic, e.gravitational, e.elasticNormal, e.elasticTangential,
                 e.dissipatedFriction, e.dissipatedDamping, e.externalWork, e.total(),
                 w.diagnostics.largestOverlapRatio, report.newtonIterations, report.residual);
    if (std::ferror(file_)) throw Error("dda::EnergyLog: error writing " + path_);
}

void EnergyLog::flush()
{
    if (std::fflush(file_) != 0 || std::ferror(file_))
    {
        throw Error("dda::EnergyLog: error writing " + path_);
    }
}

} // namespace dda
