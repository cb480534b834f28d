// Copyright (c) 2026, the colmap-dvp authors. BSD 3-Clause License, see LICENSE.
// pycolmap_dvp: both DVP commands and our map files from Python, in
// pycolmap's style. The option classes take their attributes from the
// option tables, as the commands take their options.
#include <cstring>
#include <string>
#include <type_traits>
#include <utility>

#include <glog/logging.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "colmap/exe/dvp_dense_stereo.h"
#include "colmap/mvs/dvp/priors/prior_io.h"
#include "colmap/mvs/dvp/stereo/patch_match_controller.h"

namespace py = pybind11;
using colmap::mvs::dvp::DvpPatchMatchOptions;
using colmap::mvs::dvp::DvpPriorOptions;
using colmap::mvs::dvp::Grid;

namespace {

template <typename Options, typename Visit>
void BindFields(py::class_<Options>* cls, Visit visit_fields) {
  visit_fields([&](const auto& spec, auto field) {
    using Field = std::decay_t<decltype(field(std::declval<Options&>()))>;
    cls->def_property(
        spec.name, [field](Options& options) -> Field { return field(options); },
        [field](Options& options, const Field& value) { field(options) = value; }, spec.help);
  });
  cls->def("__repr__", [visit_fields](Options& options) {
    std::string text = py::str(py::type::of(py::cast(options)).attr("__name__"));
    text += "(";
    bool first = true;
    visit_fields([&](const auto& spec, auto field) {
      text += (first ? "" : ", ") + std::string(spec.name) + "=" +
              std::string(py::repr(py::cast(field(options))));
      first = false;
    });
    return text + ")";
  });
}

// A (height, width) array that owns a copy of the grid's values.
template <typename T>
py::array_t<T> ToArray(const Grid<T>& grid) {
  py::array_t<T> array({grid.height, grid.width});
  std::memcpy(array.mutable_data(), grid.data.data(), grid.data.size() * sizeof(T));
  return array;
}

void BindOptions(py::module_& m) {
  py::class_<DvpPriorOptions> priors(m, "DvpPriorOptions",
                                     "Options of dvp_prior_extractor (--DvpPriors.*).");
  priors.def(py::init<>());
  BindFields(&priors, [](auto&& visit) { colmap::mvs::dvp::VisitDvpPriorOptions(visit); });
  py::class_<DvpPatchMatchOptions> patch_match(
      m, "DvpPatchMatchOptions", "Options of dvp_patch_match_stereo (--DvpPatchMatchStereo.*).");
  patch_match.def(py::init<>());
  BindFields(&patch_match,
             [](auto&& visit) { colmap::mvs::dvp::VisitDvpPatchMatchOptions(visit); });
}

void BindCommands(py::module_& m) {
  m.def(
      "dvp_prior_extractor",
      [](const std::string& workspace_path, const DvpPriorOptions& options) {
        py::gil_scoped_release release;
        colmap::ExtractDvpPriors(options, workspace_path);
      },
      py::arg("workspace_path"), py::arg("options") = DvpPriorOptions(),
      "Depth-edge aligned priors of a dense workspace (colmap dvp_prior_extractor).");
  m.def(
      "dvp_patch_match_stereo",
      [](const std::string& workspace_path, const DvpPatchMatchOptions& options,
         const std::string& workspace_format, const std::string& config_path) {
        py::gil_scoped_release release;
        colmap::mvs::dvp::RunDvpPatchMatch(options, workspace_path, workspace_format, config_path);
      },
      py::arg("workspace_path"), py::arg("options") = DvpPatchMatchOptions(),
      py::arg("workspace_format") = "COLMAP", py::arg("config_path") = "",
      "DVP-MVS depth and normal maps (colmap dvp_patch_match_stereo).");
}

void BindMaps(py::module_& m) {
  namespace dvp = colmap::mvs::dvp;
  m.def("read_label_map", [](const std::string& path) { return ToArray(dvp::ReadLabelMap(path)); },
        py::arg("path"), "Homogeneous-area labels, int32 (height, width); -1: no area.");
  m.def("read_float_map", [](const std::string& path) { return ToArray(dvp::ReadFloatMat(path)); },
        py::arg("path"), "A one-channel COLMAP map (prior depth, depth maps), float32.");
  m.def("read_edge_map", [](const std::string& path) { return ToArray(dvp::ReadGrayPng(path)); },
        py::arg("path"), "Roberts edges, uint8 (height, width); 255: edge.");
  m.def("priors_directory", &dvp::PriorsDirectory, py::arg("workspace_path"));
  m.def(
      "prior_paths",
      [](const std::string& workspace_path, const std::string& image_name) {
        const std::string dir = dvp::PriorsDirectory(workspace_path);
        return py::dict(py::arg("labels") = dvp::LabelMapPath(dir, image_name),
                        py::arg("edges") = dvp::EdgeMapPath(dir, image_name),
                        py::arg("depth") = dvp::PriorDepthPath(dir, image_name));
      },
      py::arg("workspace_path"), py::arg("image_name"),
      "The prior files of one image: {'labels', 'edges', 'depth'}.");
}

}  // namespace

PYBIND11_MODULE(pycolmap_dvp, m) {
  m.doc() = "DVP-MVS for COLMAP: priors, PatchMatch and their maps.";
  if (!google::IsGoogleLoggingInitialized()) {
    FLAGS_logtostderr = true;
    google::InitGoogleLogging("pycolmap_dvp");
  }
  BindOptions(m);
  BindCommands(m);
  BindMaps(m);
}
