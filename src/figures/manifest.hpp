#pragma once
// Figure manifests (YAML): the figures a CI job regenerates, each a scenario (or several panels),
// a style and the files to write.

#include <string>
#include <vector>

#include "figure_job.hpp"

namespace tptdg::figures {

struct Manifest {
  std::string output_dir;        ///< where outputs go (resolved against the manifest's directory)
  std::vector<FigureJob> figures;
};

/// Reads a manifest:
///   output_dir: ../figures          # optional; default: the manifest's directory
///   style: paper                    # optional default for the figures
///   figures:
///     - name: fig1a
///       scenario: paper-capture.yaml          # relative to the manifest
///       pursuer_strategy: pure-pursuit        # optional overrides of the scenario
///       title, caption, style, size, preset, layers, dpi, width, height   # optional
///       outputs: [fig1a.png, fig1a.svg, fig1a.pdf]
///     - name: fig1
///       panels: [{scenario: ..., title: "(a) ..."}, {scenario: ..., pursuer_strategy: ...}]
///       outputs: [fig1.pdf]
/// A missing scenario file, an unknown key or a bad value throws tptdg::Error with line and
/// column; names must be unique.
Manifest load_manifest(const std::string& path);

}  // namespace tptdg::figures
