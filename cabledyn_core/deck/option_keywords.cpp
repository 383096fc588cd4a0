#include "cabledyn_core/deck/option_keywords.hpp"

#include <array>

#include "cabledyn_core/deck/records.hpp"

namespace cabledyn::deck::detail {
namespace {

struct Spelling {
  const char* text;
  OptionKeyword keyword;
};

constexpr OptionForm S = OptionForm::kScalar;
constexpr OptionForm P = OptionForm::kPositional;
constexpr OptionForm K = OptionForm::kKeywordFirst;
constexpr OptionForm R = OptionForm::kRejected;

#define CD_OPTION(spelling, id, canonical, form) Spelling{spelling, OptionKeyword{OptionId::id, canonical, form}}

constexpr std::array kSpellings{
    CD_OPTION("g", kGravity, "g", S),
    CD_OPTION("gravity", kGravity, "g", S),
    CD_OPTION("rhoW", kWaterDensity, "rhoW", S),
    CD_OPTION("WtrDnsty", kWaterDensity, "rhoW", S),
    CD_OPTION("water_density", kWaterDensity, "rhoW", S),
    CD_OPTION("rho", kWaterDensity, "rhoW", S),
    CD_OPTION("WtrDpth", kWaterDepth, "WtrDpth", S),
    CD_OPTION("water_depth", kWaterDepth, "WtrDpth", S),
    CD_OPTION("bathymetryFile", kBathymetryFile, "bathymetryFile", S),
    CD_OPTION("bathymetry_file", kBathymetryFile, "bathymetryFile", S),
    CD_OPTION("seafloorFile", kBathymetryFile, "bathymetryFile", S),
    CD_OPTION("seafloor_file", kBathymetryFile, "bathymetryFile", S),
    CD_OPTION("kBot", kSeabedStiffness, "kBot", S),
    CD_OPTION("kb", kSeabedStiffness, "kBot", S),
    CD_OPTION("cBot", kSeabedDamping, "cBot", S),
    CD_OPTION("cb", kSeabedDamping, "cBot", S),
    CD_OPTION("frictionMu", kFrictionMu, "frictionMu", S),
    CD_OPTION("mu", kFrictionMu, "frictionMu", S),
    CD_OPTION("frictionCoefficient", kFrictionMu, "frictionMu", S),
    CD_OPTION("frictionMuAxial", kFrictionMuAxial, "frictionMuAxial", S),
    CD_OPTION("frictionMu_axial", kFrictionMuAxial, "frictionMuAxial", S),
    CD_OPTION("mu_axial", kFrictionMuAxial, "frictionMuAxial", S),
    CD_OPTION("muaxial", kFrictionMuAxial, "frictionMuAxial", S),
    CD_OPTION("frictionMuLateral", kFrictionMuLateral, "frictionMuLateral", S),
    CD_OPTION("frictionMu_lateral", kFrictionMuLateral, "frictionMuLateral", S),
    CD_OPTION("mu_lateral", kFrictionMuLateral, "frictionMuLateral", S),
    CD_OPTION("mulateral", kFrictionMuLateral, "frictionMuLateral", S),
    CD_OPTION("frictionMuNormal", kFrictionMuLateral, "frictionMuLateral", S),
    CD_OPTION("frictionMu_normal", kFrictionMuLateral, "frictionMuLateral", S),
    CD_OPTION("bodyIC", kBodyIc, "bodyIC", S),
    CD_OPTION("bodyWetting", kBodyWetting, "bodyWetting", S),
    CD_OPTION("rodHydro", kRodHydro, "rodHydro", S),
    CD_OPTION("bodyHydro", kBodyHydro, "bodyHydro", S),
    CD_OPTION("bodyScheme", kBodyScheme, "bodyScheme", S),
    CD_OPTION("bodySubstep", kBodySubstep, "bodySubstep", S),
    CD_OPTION("dtM", kDtM, "dtM", S),
    CD_OPTION("dt", kDtM, "dtM", S),
    CD_OPTION("TMax", kTMax, "TMax", S),
    CD_OPTION("RangeStart", kRangeStart, "RangeStart", S),
    CD_OPTION("range_start", kRangeStart, "RangeStart", S),
    CD_OPTION("rhoInf", kRhoInf, "rhoInf", S),
    CD_OPTION("rho_inf", kRhoInf, "rhoInf", S),
    CD_OPTION("maxStrain", kMaxStrain, "maxStrain", S),
    CD_OPTION("max_strain", kMaxStrain, "maxStrain", S),
    CD_OPTION("dynamic_solver", kDynamicSolver, "dynamic_solver", K),
    CD_OPTION("modified_newton", kModifiedNewton, "modified_newton", S),
    CD_OPTION("modifiednewton", kModifiedNewton, "modified_newton", S),
    CD_OPTION("recovery_max_substeps", kRecoveryMaxSubsteps, "recovery_max_substeps", S),
    CD_OPTION("recoverymaxsubsteps", kRecoveryMaxSubsteps, "recovery_max_substeps", S),
    CD_OPTION("adaptive_mesh", kAdaptiveMesh, "adaptive_mesh", S),
    CD_OPTION("adaptivemesh", kAdaptiveMesh, "adaptive_mesh", S),
    CD_OPTION("alpha_force_blend", kAlphaForceBlend, "alpha_force_blend", S),
    CD_OPTION("alphaforceblend", kAlphaForceBlend, "alpha_force_blend", S),
    CD_OPTION("cable_statics", kCableStatics, "cable_statics", S),
    CD_OPTION("cablestatics", kCableStatics, "cable_statics", S),
    CD_OPTION("axial_quadrature_order", kAxialQuadratureOrder, "axial_quadrature_order", S),
    CD_OPTION("axialquadratureorder", kAxialQuadratureOrder, "axial_quadrature_order", S),
    CD_OPTION("axial_quadrature", kAxialQuadratureOrder, "axial_quadrature_order", S),
    CD_OPTION("bending_quadrature_order", kBendingQuadratureOrder, "bending_quadrature_order", S),
    CD_OPTION("bendingquadratureorder", kBendingQuadratureOrder, "bending_quadrature_order", S),
    CD_OPTION("bending_quadrature", kBendingQuadratureOrder, "bending_quadrature_order", S),
    CD_OPTION("tensile_safety", kTensileSafety, "tensile_safety", S),
    CD_OPTION("tensilesafety", kTensileSafety, "tensile_safety", S),
    CD_OPTION("tensile_strain_tolerance", kTensileStrainTolerance, "tensile_strain_tolerance", S),
    CD_OPTION("tensilestraintolerance", kTensileStrainTolerance, "tensile_strain_tolerance", S),
    CD_OPTION("cable_load_feedback", kCableLoadFeedback, "cable_load_feedback", S),
    CD_OPTION("cableloadfeedback", kCableLoadFeedback, "cable_load_feedback", S),
    CD_OPTION("current", kCurrent, "current", P),
    CD_OPTION("waves", kWaves, "waves", P),
    CD_OPTION("wave", kWaves, "waves", P),
    CD_OPTION("wavetrain", kWaveTrain, "wavetrain", P),
    CD_OPTION("wave_train", kWaveTrain, "wavetrain", P),
    CD_OPTION("StreamOrder", kStreamOrder, "StreamOrder", S),
    CD_OPTION("stream_order", kStreamOrder, "StreamOrder", S),
    CD_OPTION("nModes", kNModes, "nModes", S),
    CD_OPTION("n_modes", kNModes, "nModes", S),
    CD_OPTION("modes", kNModes, "nModes", S),
    CD_OPTION("WaveSeed", kWaveSeed, "WaveSeed", S),
    CD_OPTION("wave_seed", kWaveSeed, "WaveSeed", S),
    CD_OPTION("WaveSpreading", kWaveSpreading, "WaveSpreading", S),
    CD_OPTION("wave_spreading", kWaveSpreading, "WaveSpreading", S),
    CD_OPTION("WaveDirections", kWaveDirections, "WaveDirections", S),
    CD_OPTION("wave_directions", kWaveDirections, "WaveDirections", S),
    CD_OPTION("WaveComponents", kWaveComponents, "WaveComponents", S),
    CD_OPTION("wave_components", kWaveComponents, "WaveComponents", S),
    CD_OPTION("rampTime", kRampTime, "rampTime", S),
    CD_OPTION("ramp_time", kRampTime, "rampTime", S),
    CD_OPTION("tRamp", kRampTime, "rampTime", S),
    CD_OPTION("motionFile", kMotionFile, "motionFile", S),
    CD_OPTION("controlFile", kControlFile, "controlFile", S),
    CD_OPTION("control_file", kControlFile, "controlFile", S),
    CD_OPTION("vesselMotion", kVesselMotion, "vesselMotion", S),
    CD_OPTION("vesselRAO", kVesselRao, "vesselRAO", S),
    CD_OPTION("vesselRef", kVesselRef, "vesselRef", S),
    CD_OPTION("WaterKin", kWaterKin, "WaterKin", S),
    CD_OPTION("WaveKin", kWaterKin, "WaterKin", S),
    CD_OPTION("dtWave", kDtWave, "dtWave", S),
    CD_OPTION("Currents", kCurrents, "Currents", S),
    CD_OPTION("tScheme", kTScheme, "tScheme", S),
    CD_OPTION("dtIC", kDtIc, "dtIC", S),
    CD_OPTION("TmaxIC", kTMaxIc, "TmaxIC", S),
    CD_OPTION("CdScaleIC", kCdScaleIc, "CdScaleIC", S),
    CD_OPTION("threshIC", kThreshIc, "threshIC", S),
    CD_OPTION("WriteLog", kWriteLog, "WriteLog", S),
    CD_OPTION("dtOut", kDtOut, "dtOut", S),
    CD_OPTION("CFL", kCfl, "CFL", S),
    CD_OPTION("fileIC", kFileIc, "fileIC", S),
    CD_OPTION("disableOutTime", kDisableOutTime, "disableOutTime", S),
    CD_OPTION("ICgenDynamic", kIcGenDynamic, "ICgenDynamic", S),
    // MoorDyn v2's other spellings of the same keys (MoorDyn2.cpp readOptionsLine).
    CD_OPTION("ICdt", kDtIc, "dtIC", S),
    CD_OPTION("ICTmax", kTMaxIc, "TmaxIC", S),
    CD_OPTION("ICDfac", kCdScaleIc, "CdScaleIC", S),
    CD_OPTION("ICthresh", kThreshIc, "threshIC", S),
    CD_OPTION("GenDynamicIC", kIcGenDynamic, "ICgenDynamic", S),
    CD_OPTION("ICfile", kFileIc, "fileIC", S),
    // MoorDyn-F's switch for its own output file (MoorDyn v2 ignores it with a warning).
    CD_OPTION("OutSwitch", kOutSwitch, "OutSwitch", S),
    CD_OPTION("ICmode", kIcMode, "ICmode", R),
    CD_OPTION("mu_kT", kMuKt, "mu_kT", R),
    CD_OPTION("mu_kA", kMuKa, "mu_kA", R),
    CD_OPTION("mc", kMooringFriction, "mc", R),
    CD_OPTION("cv", kMooringFriction, "cv", R),
    CD_OPTION("FricDamp", kMooringFriction, "FricDamp", R),
    CD_OPTION("StatDynFricScale", kMooringFriction, "StatDynFricScale", R),
};

#undef CD_OPTION

}  // namespace

const OptionKeyword* find_option_keyword(std::string_view spelling) noexcept {
  for (const Spelling& entry : kSpellings)
    if (iequals(spelling, entry.text)) return &entry.keyword;
  return nullptr;
}

}  // namespace cabledyn::deck::detail
