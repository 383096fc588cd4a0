// The deck as plain data (docs/deck_format.md).
//
// parse_deck (deck/parser.hpp) turns a deck's text into a Deck; the model builder turns a Deck
// into solver objects. Nothing here knows a solver type. Every row keeps the deck line it was
// read from (`line`, 1-based), so later layers can report "deck line N: ...".
//
// Conventions the parser has already applied:
// - Keywords, types and names are matched case-insensitively; `*_as_written` keeps the text.
// - End A is the fairlead (top) end and End B the anchor (lower) end. A stock MoorDyn row
//   listed anchor first (NodeA Fixed, NodeB Coupled/Vessel/Body/Free/Connect/Turbine) has
//   been swapped: Line::swapped is true, its sections are listed End A -> End B, its END
//   CONNECTIONS ends are swapped with their directions negated, and its ATTACHMENTS arc
//   lengths are measured from the new End A.
// - A 7-column MoorDyn LINES row carries one implicit section (LineSection::implicit).
// - Column order of LINE TYPES hydrodynamic coefficients is resolved from the header row.
// - Numbers are finite and not subnormal; ranges, ids and combinations are checked by
//   validation (deck/validate.hpp), which parse_deck runs.
#pragma once

#include <array>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "cabledyn_core/deck/options.hpp"

namespace cabledyn::deck {

/// The sections a deck may hold (docs/deck_format.md, "Section headers and aliases").
enum class SectionKind {
  kLineTypes, kBodies, kRodTypes, kRods, kPoints, kLines, kSections, kSyropeIc,
  kEndConnections, kEquivalentBuoyancy, kAttachments, kFailure, kControl, kTurbines,
  kExternalLoads, kOptions, kOutputs,
};

/// A section header as it appeared (sections may repeat; each header is listed).
struct SectionHeader {
  SectionKind kind{SectionKind::kOptions};
  std::string name_as_written;  ///< the header's name, dashes removed ("SOLVER OPTIONS")
  int line{0};
};

// ---- LINE TYPES -------------------------------------------------------------------------

/// EA as one number: T = EA eps.
struct LinearStiffness {
  double ea{0.0};  ///< N
};
/// EA `Es|Ed`: viscoelastic with a constant dynamic stiffness (MoorDyn ElasticMod 2).
struct ViscoelasticStiffness {
  double static_ea{0.0};   ///< Es, N
  double dynamic_ea{0.0};  ///< Ed, N (validation: Ed > Es)
};
/// EA `Es|alphaMBL|vbeta`: viscoelastic with a load-dependent dynamic stiffness
/// (MoorDyn ElasticMod 3).
struct LoadDependentStiffness {
  double static_ea{0.0};  ///< Es, N
  double alpha_mbl{0.0};  ///< alphaMBL (> 0)
  double vbeta{0.0};      ///< vbeta (> 0)
};
/// EA `SYROPE:<settings>|alpha|beta`: the Syrope working-curve model, EA_d = alpha + beta T.
struct SyropeStiffness {
  FilePath settings;  ///< the settings file, resolved against the deck's directory (not read)
  double alpha{0.0};  ///< N
  double beta{0.0};   ///< -
};
using AxialStiffness =
    std::variant<LinearStiffness, ViscoelasticStiffness, LoadDependentStiffness, SyropeStiffness>;

/// BA as one number: >= 0 a damping coefficient (N s); < 0 the damping ratio -zeta.
struct LinearDamping {
  double value{0.0};
};
/// BA `Bs|Bd` (viscoelastic) or `BA_s|BA_d` (Syrope), N s each.
struct TwoPartDamping {
  double static_part{0.0};
  double dynamic_part{0.0};
};
using AxialDamping = std::variant<LinearDamping, TwoPartDamping>;

/// Which order the four hydrodynamic columns of a 10-column row were written in.
enum class HydroColumnOrder {
  kCableDyn,  ///< Cd_n Cd_t Ca_n Ca_t (header names Cdt or Cd_t, or no header)
  kMoorDyn,   ///< Cd Ca CdAx CaAx (header names CdAx or CaAx, or MoorDyn v1's Can Cat Cdn Cdt;
              ///< always for 11- and 13-column rows)
};

/// MoorDyn v2's vortex-induced-vibration columns after CaAx: 11 columns give `Cl` (dF, cF
/// then take MoorDyn's Thorsen defaults 0.08 and 0.18), 13 give `Cl dF cF`. Cl = 0 disables
/// VIV, as in MoorDyn.
struct VivCoefficients {
  double lift_coefficient{0.0};     ///< Cl, -
  double frequency_range{0.08};     ///< dF, -
  double frequency_centre{0.18};    ///< cF, -
};

/// The four extra columns of a 14-column row, as written. All zero or all positive; all zero
/// (or a 10-column row) selects the circular-section closure GAs = EA/(2(1+0.3)),
/// GJ = EI/(1+0.3), Irt = m d^2/16, Irn = m d^2/8, which the model builder applies.
struct SectionColumns {
  double shear_stiffness{0.0};      ///< GAs, N
  double torsional_stiffness{0.0};  ///< GJ, N m^2
  double rotary_inertia_transverse{0.0};  ///< Irt, kg m
  double rotary_inertia_axial{0.0};       ///< Irn, kg m
};

struct LineType {
  std::string name;              ///< unique, case-insensitive
  double diameter{0.0};          ///< Diam, m
  double mass_per_length{0.0};   ///< MassDenInAir, kg per unstretched m (dry)
  AxialStiffness ea{LinearStiffness{}};
  std::string ea_as_written;
  AxialDamping ba{LinearDamping{}};
  std::string ba_as_written;
  double ei{0.0};                ///< N m^2; 0 selects the EI = 0 cable path
  std::optional<SectionColumns> section_columns;  ///< 14-column rows only
  double cd_normal{0.0}, cd_tangential{0.0}, ca_normal{0.0}, ca_tangential{0.0};
  HydroColumnOrder column_order{HydroColumnOrder::kCableDyn};
  std::optional<VivCoefficients> viv;  ///< 11- and 13-column MoorDyn rows only
  int line{0};
};

// ---- POINTS, LINES, SECTIONS -------------------------------------------------------------

enum class RodEndSide { kA, kB };

enum class PointKind {
  kFixed,    ///< anchor
  kCoupled,  ///< `Coupled` or `Vessel`: driven by the host or prescribed motion
  kConnect,  ///< free junction of two or more lines
  kFree,     ///< free line end (a one-line Connect)
  kBody,     ///< `Body<N>`: position is the offset in body N's frame
  kRodEnd,   ///< `Rod<N>A` / `Rod<N>B`: position replaced by the rod's end
  kTurbine,  ///< `Turbine<J>` / `T<J>`: FAST.Farm coupled point, turbine-local position
};

struct Point {
  int id{0};
  PointKind kind{PointKind::kFixed};
  std::string type_as_written;
  int object_id{0};      ///< body N, rod N or turbine J; 0 for the other kinds
  RodEndSide rod_end{RodEndSide::kA};  ///< kRodEnd only
  Vec3 position{0.0, 0.0, 0.0};        ///< m
  double mass{0.0};      ///< kg
  double volume{0.0};    ///< m^3
  double cda{0.0};       ///< m^2
  double ca{0.0};        ///< -
  bool short_form{false};  ///< 5-column row (Mass, Vol, CdA, Ca = 0)
  int line{0};
};

/// A line end: a POINT id, or a rod end named directly (`R<N>A`, `Rod<N>B`).
struct LineEnd {
  enum class Kind { kPoint, kRodEnd };
  Kind kind{Kind::kPoint};
  int id{0};  ///< the point id, or the rod id
  RodEndSide side{RodEndSide::kA};  ///< kRodEnd only
  std::string as_written;
};

struct LineSection {
  std::string type_name;  ///< a LINE TYPES name
  double length{0.0};     ///< unstretched, m
  int num_segs{0};
  bool implicit{false};   ///< the section of a 7-column MoorDyn LINES row
  int line{0};            ///< the SECTIONS row, or the LINES row for an implicit section
};

/// LINES `Outputs` flags.
struct LineOutputs {
  bool positions{false};    ///< p: <out_root>.Line<ID>.p.out
  bool tensions{false};     ///< t: <out_root>.Line<ID>.t.out
  bool range_graph{false};  ///< r: <out_root>.Line<ID>.range.out
  /// MoorDyn v2's other flags as written, once each (v U D V K c s d b: velocities, wave
  /// velocities, drag, VIV, curvature, damping, strain, strain rate, buoyancy); not written yet.
  std::string moordyn_flags;
  std::string as_written{"-"};
};

enum class LineRowForm { kThreeColumns, kFourColumns, kMoorDyn };

struct Line {
  int id{0};
  LineEnd end_a;  ///< fairlead / top
  LineEnd end_b;  ///< anchor / lower
  LineOutputs outputs;
  LineRowForm form{LineRowForm::kFourColumns};
  std::vector<LineSection> sections;  ///< End A -> End B
  bool swapped{false};  ///< written anchor first and swapped by the parser
  int line{0};
};

// ---- Optional line sections --------------------------------------------------------------

enum class LineEndSide { kA, kB };

/// END CONNECTIONS bending restraint.
struct BendingRestraint {
  enum class Kind { kPinned, kSpring, kRigid };
  Kind kind{Kind::kPinned};  ///< a numeric 0, `Pinned`, `Free`, `Zero` are kPinned
  double stiffness{0.0};     ///< kSpring: N m/rad
  std::string as_written;
};

/// The torsion columns of a 10- or 11-column END CONNECTIONS row.
struct TorsionRestraint {
  enum class Kind { kFree, kSpring, kRigid };
  Kind kind{Kind::kFree};
  double stiffness{0.0};        ///< kSpring: N m/rad
  std::string as_written;
  Vec3 normal{0.0, 0.0, 0.0};   ///< NxX NxY NxZ normalised (validation: non-zero, not along Ez)
  Vec3 normal_as_written{0.0, 0.0, 0.0};
  std::optional<double> pretwist_deg;  ///< 11th column
};

struct EndConnection {
  int line_id{0};
  LineEndSide end{LineEndSide::kA};  ///< after any line swap
  std::string end_as_written;
  BendingRestraint bending;
  Vec3 direction{0.0, 0.0, 0.0};     ///< Ez normalised, along End A -> End B (after swap)
  Vec3 direction_as_written{0.0, 0.0, 0.0};
  std::optional<TorsionRestraint> torsion;
  bool swapped{false};               ///< end and direction changed by a line swap
  int line{0};
};

/// EQUIVALENT BUOYANCY: rewrites a line type's Diam and MassDenInAir (the model builder
/// applies it with the final rhoW and g: m = w/g + rhoW pi d^2/4).
struct EquivalentBuoyancy {
  std::string type_name;
  double diameter{0.0};          ///< m
  double submerged_weight{0.0};  ///< N/m, + down, - uplift
  int line{0};
};

/// ATTACHMENTS: a lumped mass/buoy at one arc length, or a series `first:pitch:last`.
struct Attachment {
  int line_id{0};
  /// Arc lengths from End A (after any swap), m: first, first + pitch, ..., last.
  double first{0.0}, pitch{0.0}, last{0.0};
  int count{1};                  ///< number of identical attachments (1 for a single one)
  std::string arc_as_written;    ///< measured from the deck's NodeA
  double mass{0.0};              ///< kg
  double volume{0.0};            ///< m^3
  double cda{0.0};               ///< m^2, normal
  double ca{0.0};                ///< -
  double cdax{0.0};              ///< m^2, axial (optional column, default 0)
  int line{0};
};

/// SYROPE IC: prior load history of Syrope lines.
struct SyropeIc {
  std::vector<int> line_ids;
  double t_max0{0.0};   ///< N, running maximum tension
  double t_mean0{0.0};  ///< N (accepted, not used)
  int line{0};
};

/// FAILURE: detaches lines from a point at a time or a tension.
struct Failure {
  int id{0};
  int point_id{0};
  std::string point_as_written;  ///< `P<n>` or `<n>`
  std::vector<int> line_ids;
  double fail_time{0.0};     ///< s; 0 disables the time trigger
  double fail_tension{0.0};  ///< N; 0 disables the tension trigger
  int line{0};
};

/// CONTROL: lines driven by an OpenFAST ServoDyn cable-control channel.
struct Control {
  int channel{0};
  std::vector<int> line_ids;
  int line{0};
};

// ---- Objects -----------------------------------------------------------------------------

/// TURBINES (standalone FAST.Farm decks).
struct Turbine {
  int id{0};  ///< J
  Vec3 position{0.0, 0.0, 0.0};  ///< X0 Y0 Z0, m
  /// PtfmSurge PtfmSway PtfmHeave (m) PtfmRoll PtfmPitch PtfmYaw (deg); zero when absent.
  std::array<double, 6> platform_init{};
  bool has_platform_init{false};
  int line{0};
};

enum class BodyKind {
  kPoint3,   ///< 3-DOF buoy or clump
  kRigid6,   ///< free 6-DOF rigid body (`Rigid6`, MoorDyn `Free`)
  kCoupled,  ///< Rigid6 whose pose follows the host or motionFile (`Coupled`, `Vessel`)
  /// Held at its deck pose whatever the host does (MoorDyn's `Fixed`, `Anchor`, `Fix`): a
  /// frame for Body<N> points, never in a host's coupled vector.
  kFixed,
  /// MoorDyn v2 `CoupledPinned`: the host drives the position, the rotation is free. Parsed;
  /// the model builder refuses it by name.
  kCoupledPinned,
};

enum class BodyRowForm {
  kCableDyn,  ///< 15 columns, or 18 with Ixx Iyy Izz
  kMoorDyn,   ///< 14-column MoorDyn v2 row with CG and bar lists
};

struct Body {
  int id{0};
  BodyKind kind{BodyKind::kRigid6};
  BodyRowForm form{BodyRowForm::kCableDyn};
  std::string type_as_written;
  Vec3 position{0.0, 0.0, 0.0};      ///< reference point, m
  Vec3 attitude_deg{0.0, 0.0, 0.0};  ///< roll pitch yaw, intrinsic x-y'-z''
  double mass{0.0};                  ///< kg
  double volume{0.0};                ///< m^3
  double c33{0.0};                   ///< N/m (CableDyn rows)
  double c44{0.0}, c55{0.0};         ///< N m/rad (CableDyn rows)
  double cda{0.0};                   ///< m^2 (MoorDyn rows: the isotropic translational value)
  double ca{0.0};
  Vec3 inertia{0.0, 0.0, 0.0};       ///< Ixx Iyy Izz, kg m^2 (MoorDyn rows: about the CG)
  bool has_inertia{false};           ///< 18-column or MoorDyn row
  Vec3 center_of_gravity{0.0, 0.0, 0.0};  ///< MoorDyn rows: body frame, from the reference point
  int line{0};
};

/// EXTERNAL LOADS: F - Blin v - Bquad |v| v on a Rigid6 body's reference point.
struct ExternalLoad {
  enum class Frame { kGlobal, kLocal };
  int id{0};
  int body_id{0};
  std::string object_as_written;
  Frame frame{Frame::kGlobal};       ///< CSys `G` (or `-`) global, `L` body axes
  Vec3 force{0.0, 0.0, 0.0};         ///< N
  Vec3 linear_damping{0.0, 0.0, 0.0};     ///< N s/m per axis
  Vec3 quadratic_damping{0.0, 0.0, 0.0};  ///< N s^2/m^2 per axis
  bool csys_third{false};            ///< written `ID Object CSys Fext Blin Bquad`
  int line{0};
};

struct RodType {
  std::string name;
  double diameter{0.0};         ///< m
  double mass_per_length{0.0};  ///< kg/m
  double cd{0.0}, ca{0.0};      ///< transverse
  double cd_end{0.0}, ca_end{0.0};   ///< MoorDyn end coefficients (columns 6-7)
  double cd_axial{0.0}, ca_axial{0.0};  ///< columns 8-9 (CableDyn extension), default 0
  bool has_axial_columns{false};
  int line{0};
};

enum class RodKind { kFree, kFixed, kPinned, kCoupled, kBody, kBodyPinned };

struct Rod {
  int id{0};
  std::string type_name;
  RodKind kind{RodKind::kFree};
  int body_id{0};  ///< kBody, kBodyPinned
  std::string kind_as_written;
  Vec3 end_a{0.0, 0.0, 0.0};  ///< m (body frame for kBody, kBodyPinned)
  Vec3 end_b{0.0, 0.0, 0.0};
  int num_segs{0};            ///< 0 declares a zero-length rod
  bool output_positions{false};  ///< Outputs `p`
  std::string outputs_as_written{"-"};
  int line{0};
};

/// One OUTPUTS channel token, as written (the outputs layer parses and validates it).
struct OutputChannel {
  std::string name;
  int line{0};
};

// ---- The deck ----------------------------------------------------------------------------

struct Deck {
  std::string file_name;  ///< as given to the parser
  std::string directory;  ///< prefix for relative auxiliary paths ("" or ending in '/' or '\\')
  std::vector<SectionHeader> headers;
  /// The first non-blank line names MoorDyn (a MoorDyn input file's banner).
  bool moordyn_banner{false};

  std::vector<LineType> line_types;
  std::vector<Point> points;
  std::vector<Line> lines;
  std::vector<SyropeIc> syrope_ic;
  std::vector<EndConnection> end_connections;
  std::vector<EquivalentBuoyancy> equivalent_buoyancy;
  std::vector<Attachment> attachments;
  std::vector<Failure> failures;
  std::vector<Control> controls;
  std::vector<Turbine> turbines;
  std::vector<Body> bodies;
  std::vector<ExternalLoad> external_loads;
  std::vector<RodType> rod_types;
  std::vector<Rod> rods;
  Options options;
  std::vector<OutputChannel> outputs;

  /// True if a section of this kind appeared (even with no rows).
  bool has_section(SectionKind kind) const noexcept;
};

/// Lookups by id or name (case-insensitive for names); nullptr if absent.
const Point* find_point(const Deck& deck, int id) noexcept;
const Line* find_line(const Deck& deck, int id) noexcept;
const LineType* find_line_type(const Deck& deck, const std::string& name) noexcept;
const Body* find_body(const Deck& deck, int id) noexcept;
const Rod* find_rod(const Deck& deck, int id) noexcept;
const RodType* find_rod_type(const Deck& deck, const std::string& name) noexcept;
const Turbine* find_turbine(const Deck& deck, int id) noexcept;

/// True if an EI = 0 line type, as a section uses it, is net-buoyant: its dry mass (or the
/// mass an EQUIVALENT BUOYANCY row gives it) is at most the mass of the water it displaces.
/// MoorDyn floats such a line; the original CableDyn refuses it, and so does our model builder
/// (by name, when the deck is run). False for finite-EI types and when g = 0 with an
/// EQUIVALENT BUOYANCY row (that row's own error).
bool is_net_buoyant(const Deck& deck, const LineType& type) noexcept;

/// The canonical name of a section ("LINE TYPES").
const char* section_name(SectionKind kind) noexcept;

}  // namespace cabledyn::deck
