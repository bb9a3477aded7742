#include "seastrip/io/json.hpp"

namespace seastrip::io {

nlohmann::json matrix_to_json(const Eigen::MatrixXd& m) {
  nlohmann::json rows = nlohmann::json::array();
  for (Eigen::Index i = 0; i < m.rows(); ++i) {
    nlohmann::json row = nlohmann::json::array();
    for (Eigen::Index j = 0; j < m.cols(); ++j) row.push_back(m(i, j));
    rows.push_back(row);
  }
  return rows;
}

nlohmann::json to_json(const Hydrostatics& h) {
  return {
      {"volume", h.volume},
      {"displacement_mass", h.displacement_mass},
      {"mass", h.mass},
      {"lcb", h.lcb},
      {"lcf", h.lcf},
      {"kb", h.kb},
      {"kg", h.kg},
      {"awp", h.waterplane_area},
      {"centre_of_buoyancy", {h.centre_of_buoyancy.x(), h.centre_of_buoyancy.y(), h.centre_of_buoyancy.z()}},
      {"centre_of_gravity", {h.centre_of_gravity.x(), h.centre_of_gravity.y(), h.centre_of_gravity.z()}},
      {"transverse_inertia", h.transverse_inertia},
      {"longitudinal_inertia", h.longitudinal_inertia},
      {"bmt", h.bmt},
      {"bml", h.bml},
      {"gmt", h.gmt},
      {"gml", h.gml},
      {"stiffness", matrix_to_json(h.stiffness)},
  };
}

nlohmann::json to_json(const Section& s) {
  nlohmann::json contours = nlohmann::json::array();
  for (const auto& c : s.contours) {
    nlohmann::json pts = nlohmann::json::array();
    for (const auto& p : c.points) pts.push_back({p.x(), p.y()});
    contours.push_back({{"closed", c.closed}, {"points", pts}});
  }
  return {{"waterline_breadth", s.waterline_breadth},
          {"draft", s.draft},
          {"area", s.area},
          {"area_coefficient", s.area_coefficient},
          {"centroid", {s.centroid.x(), s.centroid.y()}},
          {"symmetric", s.symmetric},
          {"empty", s.empty()},
          {"multiple_contours", s.multiple_contours()},
          {"contours", contours}};
}

nlohmann::json hydrostatics_json(const PreparedCase& pc) {
  nlohmann::json j = to_json(pc.from_mesh);
  j["name"] = pc.case_file.name;
  j["from_strips"] = to_json(pc.from_strips);
  j["from_strips"]["strips"] = pc.strips.size();
  j["draft"] = pc.case_file.loading.draft;
  j["trim"] = pc.case_file.loading.trim;
  j["mesh"] = {{"source", pc.hull.source},
               {"vertices", pc.hull.mesh.vertex_count()},
               {"triangles", pc.hull.mesh.triangle_count()},
               {"merged_vertices", pc.hull.report.merged_vertices},
               {"flipped_triangles", pc.hull.report.flipped_triangles},
               {"closed_gaps", pc.hull.report.closed_gaps},
               {"open_boundaries", pc.hull.report.open_boundaries.size()},
               {"length_overall", pc.floating.length_overall},
               {"breadth_overall", pc.floating.breadth_overall},
               {"depth", pc.floating.depth}};
  j["warnings"] = pc.warnings;
  return j;
}

nlohmann::json sections_json(const PreparedCase& pc) {
  nlohmann::json strips = nlohmann::json::array();
  for (const Strip& s : pc.strips) {
    nlohmann::json js = to_json(s.section);
    js["x"] = s.x;
    js["length"] = s.length;
    strips.push_back(js);
  }
  return {{"name", pc.case_file.name}, {"strips", strips}, {"warnings", pc.warnings}};
}

}  // namespace seastrip::io
