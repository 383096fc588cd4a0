// The OPTIONS keywords: every accepted spelling mapped to its canonical keyword. Internal to
// deck/; docs/options.md is the table for users.
#pragma once

#include <string_view>

namespace cabledyn::deck::detail {

enum class OptionId {
  kGravity, kWaterDensity, kWaterDepth, kBathymetryFile, kSeabedStiffness, kSeabedDamping,
  kFrictionMu, kFrictionMuAxial, kFrictionMuLateral,
  kBodyIc, kBodyWetting, kRodHydro, kBodyHydro, kBodyScheme, kBodySubstep, kDtM, kTMax,
  kRangeStart,
  kRhoInf, kMaxStrain, kDynamicSolver, kModifiedNewton, kRecoveryMaxSubsteps,
  kAdaptiveMesh, kAlphaForceBlend, kCableStatics, kAxialQuadratureOrder,
  kBendingQuadratureOrder, kTensileSafety, kTensileStrainTolerance, kCableLoadFeedback,
  kCurrent, kWaves, kWaveTrain, kStreamOrder, kNModes, kWaveSeed, kWaveSpreading,
  kWaveDirections, kWaveComponents, kRampTime, kMotionFile, kControlFile, kVesselMotion, kVesselRao,
  kVesselRef, kWaterKin, kDtWave, kCurrents,
  // MoorDyn compatibility (accepted and ignored).
  kTScheme, kDtIc, kTMaxIc, kCdScaleIc, kThreshIc, kWriteLog, kDtOut, kCfl, kFileIc,
  kDisableOutTime, kIcGenDynamic, kOutSwitch,
  // Rejected by name.
  kIcMode, kMuKt, kMuKa, kMooringFriction,
};

/// How the keyword's row is written.
enum class OptionForm { kScalar, kPositional, kKeywordFirst, kRejected };

struct OptionKeyword {
  OptionId id;
  const char* canonical;
  OptionForm form;
};

/// The keyword a spelling names (case-insensitive), or nullptr if it names none.
const OptionKeyword* find_option_keyword(std::string_view spelling) noexcept;

}  // namespace cabledyn::deck::detail
