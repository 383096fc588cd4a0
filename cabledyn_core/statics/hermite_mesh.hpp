// Meshes of a bending cable made by its static solve, and the transfer of a state between
// them. spec: "Static equilibrium / Hermite path", step 3 (a deck mesh too coarse for the
// bending length refined by powers of two until the elements are at most half the bending
// length; a mesh graded geometrically toward a restrained end whose boundary layer sqrt(EI/T)
// is shorter than its element), step 4 (the elements of a compressed window split before the
// compression is rejected) and the fallback list (mesh sequencing: coarse levels preserving the
// section interfaces, a state prolonged through the Hermite interpolant).
//
// Every mesh here keeps the deck's sections (their types, EI and lengths), so section, load and
// contact-diameter interfaces stay nodes; only the element lengths inside a section change.
#pragma once

#include <memory>
#include <vector>

#include <Eigen/Core>

#include "cabledyn_core/line/hermite_line.hpp"

namespace cabledyn::statics {

/// The bending length (EI/|w|)^(1/3) of an element (m): the length over which bending
/// competes with the submerged weight (spec step 2). Infinite for a weightless element.
double bending_length(const line::HermiteElementData& element);

/// The smallest power of two f >= 1 such that every element of the line, split into f equal
/// parts, is at most half its bending length. 1: the mesh already resolves it.
int refinement_factor(const line::HermiteLine& line);

/// The sections with every element split into `factor` equal elements. Sections of equal
/// elements stay equal (NumSegs x factor), so the result is the mesh a deck with that NumSegs
/// gives, and every node of the old mesh is a node of the new one.
std::vector<line::HermiteSection> refined_sections(const std::vector<line::HermiteSection>& sections, int factor);

/// The sections with the section at `end` (0: End A, 1: End B) graded geometrically toward
/// that end: its first element `first_length`, each next one `ratio` times longer, until they
/// reach the section's own element length at that end, the rest of the section equal elements
/// no longer than that. A first_length not shorter than that element changes nothing.
std::vector<line::HermiteSection> graded_sections(const std::vector<line::HermiteSection>& sections, int end,
                                                  double first_length, double ratio = 1.3);

/// The line's sections with the listed elements (0-based, line numbering) each split in two.
std::vector<line::HermiteSection> split_sections(const line::HermiteLine& line, const std::vector<int>& elements);

/// The sections with every section's NumSegs halved (rounded up; a section of explicit
/// element lengths is made equal first), or the input when no section can be halved
/// (every section one element).
std::vector<line::HermiteSection> coarsened_sections(const std::vector<line::HermiteSection>& sections);

/// A line like `like` (name, environment, quadrature) on other sections.
std::unique_ptr<line::HermiteLine> line_on(const line::HermiteLine& like,
                                           const std::vector<line::HermiteSection>& sections);

/// The state of `from` (q_from, 6 per node) carried to the nodes of `to` through the cubic
/// Hermite interpolant along the unstretched arc length: positions r(s) and tangents
/// m = dr/ds. `to` must have the same unstretched length (the same sections, remeshed); a node
/// of `to` that is a node of `from` gets its values exactly.
Eigen::VectorXd prolong_state(const line::HermiteLine& from, const Eigen::VectorXd& q_from,
                              const line::HermiteLine& to);

}  // namespace cabledyn::statics
