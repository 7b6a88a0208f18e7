// SPDX-License-Identifier: GPL-3.0-or-later
#include "widgets/view/scene.hpp"

#include "cablecell/compute/rotation.hpp"
#include "cablecell/model/drive_rule.hpp"

#include <vtkActor.h>
#include <vtkAlgorithmOutput.h>
#include <vtkCamera.h>
#include <vtkCellArray.h>
#include <vtkCellPicker.h>
#include <vtkCoordinate.h>
#include <vtkCubeSource.h>
#include <vtkCylinderSource.h>
#include <vtkInteractorObserver.h>
#include <vtkLineSource.h>
#include <vtkLookupTable.h>
#include <vtkMatrix4x4.h>
#include <vtkOBJReader.h>
#include <vtkOutlineSource.h>
#include <vtkPoints.h>
#include <vtkPolyData.h>
#include <vtkPolyDataMapper.h>
#include <vtkProperty.h>
#include <vtkProperty2D.h>
#include <vtkRenderer.h>
#include <vtkSTLReader.h>
#include <vtkScalarBarActor.h>
#include <vtkSphereSource.h>
#include <vtkTextActor.h>
#include <vtkTextProperty.h>
#include <vtkTransform.h>
#include <vtkTubeFilter.h>
#include <vtkUnsignedCharArray.h>
#include <vtkVertexGlyphFilter.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <exception>
#include <numbers>

namespace cablecell::widgets {

namespace {

using model::Vec3;

constexpr double kCableRadius = 0.05;  // drawn radius (m): the real 7.5 mm would be invisible
constexpr double kBeamRadius = 0.18;
constexpr double kExitPointRadius = 0.09;
constexpr double kAnchorRadius = 0.07;
constexpr double kDeg = 180.0 / std::numbers::pi;

// The scene may hold an r from before an edit added or removed parameters: the missing values
// are the parameters' initial ones, extra values are dropped.
std::vector<double> full_r(const model::Cell& cell, const compute::ParameterVector& r) {
  std::vector<double> out;
  out.reserve(cell.parameters.size());
  for (std::size_t k = 0; k < cell.parameters.size(); ++k) {
    const auto K = static_cast<Eigen::Index>(k);
    out.push_back(K < r.size() ? r[K] : cell.parameters[k].initial);
  }
  return out;
}

vtkSmartPointer<vtkActor> actor_for(vtkAlgorithmOutput* port) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputConnection(port);
  mapper->ScalarVisibilityOff();
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

vtkSmartPointer<vtkActor> actor_for(vtkPolyData* data) {
  vtkNew<vtkPolyDataMapper> mapper;
  mapper->SetInputData(data);
  auto actor = vtkSmartPointer<vtkActor>::New();
  actor->SetMapper(mapper);
  return actor;
}

vtkSmartPointer<vtkActor> tube(const Vec3& a, const Vec3& b, double radius, int sides) {
  vtkNew<vtkLineSource> line;
  line->SetPoint1(a.data());
  line->SetPoint2(b.data());
  vtkNew<vtkTubeFilter> filter;
  filter->SetInputConnection(line->GetOutputPort());
  filter->SetRadius(radius);
  filter->SetNumberOfSides(sides);
  filter->CappingOn();
  return actor_for(filter->GetOutputPort());
}

// A tube along a polyline (a catenary cable).
vtkSmartPointer<vtkActor> tube(const std::vector<Vec3>& polyline, double radius, int sides) {
  vtkNew<vtkPoints> points;
  vtkNew<vtkCellArray> lines;
  lines->InsertNextCell(static_cast<int>(polyline.size()));
  for (const Vec3& p : polyline) lines->InsertCellPoint(points->InsertNextPoint(p.data()));
  vtkNew<vtkPolyData> data;
  data->SetPoints(points);
  data->SetLines(lines);
  vtkNew<vtkTubeFilter> filter;
  filter->SetInputData(data);
  filter->SetRadius(radius);
  filter->SetNumberOfSides(sides);
  filter->CappingOn();
  return actor_for(filter->GetOutputPort());
}

vtkSmartPointer<vtkActor> sphere(const Vec3& center, double radius) {
  vtkNew<vtkSphereSource> source;
  source->SetCenter(center.data());
  source->SetRadius(radius);
  source->SetThetaResolution(16);
  source->SetPhiResolution(12);
  return actor_for(source->GetOutputPort());
}

vtkSmartPointer<vtkActor> box(const Vec3& size) {
  vtkNew<vtkCubeSource> source;
  source->SetXLength(size.x());
  source->SetYLength(size.y());
  source->SetZLength(size.z());
  return actor_for(source->GetOutputPort());
}

// translate · Rz · Ry · Rx, the cell's Euler convention.
vtkSmartPointer<vtkTransform> placement(const Vec3& translation, const Vec3& angles) {
  auto t = vtkSmartPointer<vtkTransform>::New();
  t->Translate(translation.data());
  t->RotateZ(angles.z() * kDeg);
  t->RotateY(angles.y() * kDeg);
  t->RotateX(angles.x() * kDeg);
  return t;
}

void set_color(vtkActor* actor, const double rgb[3], double opacity = 1.0) {
  actor->GetProperty()->SetColor(rgb[0], rgb[1], rgb[2]);
  actor->GetProperty()->SetOpacity(opacity);
}

void set_color(vtkActor* actor, double r, double g, double b, double opacity = 1.0) {
  const double rgb[3] = {r, g, b};
  set_color(actor, rgb, opacity);
}

vtkSmartPointer<vtkActor> mesh_actor(const std::filesystem::path& file) {
  const std::string ext = [&] {
    std::string e = file.extension().string();
    std::transform(e.begin(), e.end(), e.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return e;
  }();
  if (ext == ".stl") {
    vtkNew<vtkSTLReader> reader;
    reader->SetFileName(file.string().c_str());
    reader->Update();
    return actor_for(reader->GetOutputPort());
  }
  if (ext == ".obj") {
    vtkNew<vtkOBJReader> reader;
    reader->SetFileName(file.string().c_str());
    reader->Update();
    return actor_for(reader->GetOutputPort());
  }
  return nullptr;
}

}  // namespace

double crane_rail_position(const model::Cell& cell, std::size_t crane, const compute::ParameterVector& r) {
  return model::crane_rail_position(cell, cell.cranes[crane], full_r(cell, r));
}

double base_bridge_position(const model::Cell& cell, std::size_t base, const compute::ParameterVector& r) {
  return model::base_bridge_position(cell, cell.bases[base], full_r(cell, r));
}

Vec3 bridge_start(const model::Cell& cell, std::size_t crane, const compute::ParameterVector& r) {
  return model::bridge_start(cell.cranes[crane], crane_rail_position(cell, crane, r));
}

// A cell being edited may still name a crane that is gone: its base is then not drawn, and its
// exit points sit at their offsets from the origin so their cables still show.
Vec3 base_reference_point(const model::Cell& cell, std::size_t base, const compute::ParameterVector& r) {
  const auto& b = cell.bases[base];
  if (cell.find_crane(b.crane) == nullptr) return Vec3::Zero();
  return model::base_reference_point(cell, b, full_r(cell, r));
}

Vec3 exit_point_world(const model::Cell& cell, std::size_t base, std::size_t exit_point,
                      const compute::ParameterVector& r) {
  const auto& b = cell.bases[base];
  const auto& e = b.exit_points[exit_point];
  if (cell.find_crane(b.crane) == nullptr) return e.offset;
  return model::exit_point_position(cell, b, e, full_r(cell, r));
}

Vec3 anchor_world(const model::Anchor& anchor, const compute::Pose& pose) {
  return pose.position + compute::rotation_matrix(pose.angles) * anchor.position;
}

CellScene::CellScene()
    : renderer_(vtkSmartPointer<vtkRenderer>::New()),
      tension_colors_(vtkSmartPointer<vtkLookupTable>::New()),
      color_bar_(vtkSmartPointer<vtkScalarBarActor>::New()),
      status_text_(vtkSmartPointer<vtkTextActor>::New()) {
  renderer_->SetBackground(0.93, 0.94, 0.96);
  renderer_->SetBackgroundAlpha(1.0);
  renderer_->GradientBackgroundOff();

  // Blue (slack) to yellow (at the limit): red stays free for "infeasible".
  tension_colors_->SetHueRange(0.66, 0.14);
  tension_colors_->SetSaturationRange(0.85, 0.95);
  tension_colors_->SetValueRange(0.85, 1.0);
  tension_colors_->SetNumberOfTableValues(256);
  tension_colors_->Build();

  color_bar_->SetLookupTable(tension_colors_);
  color_bar_->SetTitle("Tension (N)");
  color_bar_->SetNumberOfLabels(5);
  color_bar_->SetLabelFormat("%.0f");
  color_bar_->SetMaximumWidthInPixels(90);
  color_bar_->SetPosition(0.89, 0.1);
  color_bar_->SetWidth(0.1);
  color_bar_->SetHeight(0.8);
  color_bar_->GetTitleTextProperty()->SetColor(0.1, 0.1, 0.1);
  color_bar_->GetLabelTextProperty()->SetColor(0.1, 0.1, 0.1);
  color_bar_->GetTitleTextProperty()->SetFontSize(12);
  color_bar_->PickableOff();
  renderer_->AddViewProp(color_bar_);

  status_text_->GetTextProperty()->SetColor(0.1, 0.1, 0.1);
  status_text_->GetTextProperty()->SetFontSize(14);
  status_text_->SetDisplayPosition(10, 10);
  status_text_->PickableOff();
  renderer_->AddViewProp(status_text_);

  highlight_source_ = vtkSmartPointer<vtkOutlineSource>::New();
  highlight_ = actor_for(highlight_source_->GetOutputPort());
  set_color(highlight_, 0.85, 0.1, 0.85);
  highlight_->GetProperty()->SetLineWidth(2.5);
  highlight_->PickableOff();
  highlight_->VisibilityOff();
  renderer_->AddActor(highlight_);
}

CellScene::~CellScene() = default;

void CellScene::clearGroup(std::vector<vtkSmartPointer<vtkProp>>& group) {
  for (auto& prop : group) {
    renderer_->RemoveViewProp(prop);
    elements_.erase(prop.Get());
  }
  group.clear();
}

vtkActor* CellScene::addActor(std::vector<vtkSmartPointer<vtkProp>>& group, vtkSmartPointer<vtkActor> actor,
                              const ElementRef& ref) {
  if (!actor) return nullptr;
  if (ref.valid()) {
    elements_[actor.Get()] = ref;
  } else {
    actor->PickableOff();
  }
  renderer_->AddActor(actor);
  group.push_back(actor);
  return actor.Get();
}

void CellScene::setCell(const model::Cell& cell, const std::filesystem::path& base_dir) {
  cell_ = cell;
  base_dir_ = base_dir;
  geometry_.reset();
  interference_.reset();
  contacts_.clear();
  try {
    geometry_.emplace(cell_);
    interference_ = std::make_unique<compute::InterferenceChecker>(cell_, *geometry_, base_dir_);
  } catch (const std::exception&) {
    // An invalid cell (the editor refuses most, a file may still hold one) or an unreadable
    // mesh: the scene is drawn without the catenary curves and the interference highlight.
    interference_.reset();
  }
  r_ = compute::ParameterVector(static_cast<Eigen::Index>(cell.parameters.size()));
  for (std::size_t k = 0; k < cell.parameters.size(); ++k)
    r_[static_cast<Eigen::Index>(k)] = cell.parameters[k].initial;
  buildStatic();
  buildMoving();
  if (bounds_lower_.size() != r_.size()) {
    bounds_lower_.resize(0);
    bounds_upper_.resize(0);
  }
  if (optimum_.size() != r_.size()) optimum_.resize(0);
  buildBounds();
  updateHighlight();
  if (!camera_placed_) {
    setCameraView(CameraView::Iso);
    camera_placed_ = true;
  }
}

void CellScene::setConfiguration(const compute::ParameterVector& r, const compute::Pose& pose,
                                 const PoseEvaluation& eval) {
  r_ = r;
  pose_ = pose;
  eval_ = eval;
  buildMoving();
  buildBounds();
  updateHighlight();
}

void CellScene::buildStatic() {
  clearGroup(static_props_);
  const auto& building = cell_.building;
  const Vec3 lo = building.min_corner;
  const Vec3 hi = building.max_corner();

  // Floor grid, one line per metre.
  {
    vtkNew<vtkPoints> points;
    vtkNew<vtkCellArray> lines;
    auto add_line = [&](const Vec3& a, const Vec3& b) {
      const vtkIdType ids[2] = {points->InsertNextPoint(a.data()), points->InsertNextPoint(b.data())};
      lines->InsertNextCell(2, ids);
    };
    const double z = lo.z() + 0.002;
    for (double x = std::ceil(lo.x()); x <= hi.x() + 1e-9; x += 1.0)
      add_line(Vec3(x, lo.y(), z), Vec3(x, hi.y(), z));
    for (double y = std::ceil(lo.y()); y <= hi.y() + 1e-9; y += 1.0)
      add_line(Vec3(lo.x(), y, z), Vec3(hi.x(), y, z));
    vtkNew<vtkPolyData> grid;
    grid->SetPoints(points);
    grid->SetLines(lines);
    vtkActor* actor = addActor(static_props_, actor_for(grid.Get()), {});
    set_color(actor, 0.7, 0.72, 0.75);
  }
  // Floor slab and translucent walls.
  {
    vtkNew<vtkCubeSource> walls;
    walls->SetBounds(lo.x(), hi.x(), lo.y(), hi.y(), lo.z(), hi.z());
    vtkActor* actor = addActor(static_props_, actor_for(walls->GetOutputPort()), {});
    set_color(actor, 0.6, 0.75, 0.9, 0.08);
    actor->GetProperty()->BackfaceCullingOff();
    vtkNew<vtkOutlineSource> edges;
    edges->SetBounds(lo.x(), hi.x(), lo.y(), hi.y(), lo.z(), hi.z());
    // The edges (not the walls, which would catch every click) pick the building.
    vtkActor* outline =
        addActor(static_props_, actor_for(edges->GetOutputPort()), {ElementKind::Building, {}});
    set_color(outline, 0.45, 0.5, 0.6);
  }
  // Obstacles.
  for (const auto& obstacle : building.obstacles) {
    const ElementRef ref{ElementKind::Obstacle, obstacle.id};
    vtkSmartPointer<vtkActor> actor;
    if (const auto* b = std::get_if<model::BoxShape>(&obstacle.shape)) {
      actor = box(b->size);
      actor->SetUserTransform(placement(b->center, b->rotation));
    } else if (const auto* c = std::get_if<model::CylinderShape>(&obstacle.shape)) {
      vtkNew<vtkCylinderSource> source;
      source->SetRadius(c->radius);
      source->SetHeight(c->height);
      source->SetResolution(32);
      actor = actor_for(source->GetOutputPort());
      auto t = placement(c->center, c->rotation);
      t->RotateX(90.0);  // VTK's cylinder axis is y; the model's is z
      actor->SetUserTransform(t);
    } else if (const auto* m = std::get_if<model::MeshShape>(&obstacle.shape)) {
      std::filesystem::path file(m->path);
      if (file.is_relative() && !base_dir_.empty()) file = base_dir_ / file;
      actor = mesh_actor(file);
      if (actor) {
        auto t = placement(m->translation, m->rotation);
        t->Scale(m->scale, m->scale, m->scale);
        actor->SetUserTransform(t);
      }
    }
    if (vtkActor* a = addActor(static_props_, actor, ref)) set_color(a, 0.55, 0.45, 0.4);
  }
  // Workspace box (positions of O_p) and its discretised positions.
  {
    const auto& p = cell_.performance;
    vtkNew<vtkOutlineSource> outline;
    outline->SetBounds(p.x.min, p.x.max, p.y.min, p.y.max, p.z.min, p.z.max);
    vtkActor* actor =
        addActor(static_props_, actor_for(outline->GetOutputPort()), {ElementKind::Performance, {}});
    set_color(actor, 0.1, 0.5, 0.2);
    actor->GetProperty()->SetLineWidth(1.5);
    vtkNew<vtkPoints> points;
    const int nx = std::max(1, p.x.samples), ny = std::max(1, p.y.samples), nz = std::max(1, p.z.samples);
    if (static_cast<long long>(nx) * ny * nz <= 20000) {
      for (int i = 0; i < nx; ++i) {
        for (int j = 0; j < ny; ++j) {
          for (int k = 0; k < nz; ++k) points->InsertNextPoint(p.x.value(i), p.y.value(j), p.z.value(k));
        }
      }
    }
    vtkNew<vtkPolyData> cloud;
    cloud->SetPoints(points);
    vtkNew<vtkVertexGlyphFilter> glyphs;
    glyphs->SetInputData(cloud);
    vtkActor* dots =
        addActor(static_props_, actor_for(glyphs->GetOutputPort()), {ElementKind::Performance, {}});
    set_color(dots, 0.1, 0.5, 0.2);
    dots->GetProperty()->SetPointSize(7);
    dots->GetProperty()->RenderPointsAsSpheresOn();
  }
}

void CellScene::buildMoving() {
  clearGroup(moving_props_);
  cable_ends_.clear();
  cable_colors_.clear();

  // Bridges (and rails when the crane travels).
  for (std::size_t k = 0; k < cell_.cranes.size(); ++k) {
    const auto& crane = cell_.cranes[k];
    const ElementRef ref{ElementKind::Crane, crane.id};
    const Vec3 lift(0, 0, 0.35);
    const Vec3 start = bridge_start(cell_, k, r_) + lift;
    const Vec3 end = start + crane.bridge_length * crane.bridge_direction;
    vtkActor* beam = addActor(moving_props_, tube(start, end, kBeamRadius, 4), ref);
    set_color(beam, 0.35, 0.4, 0.5);
    if (crane.rail_max > crane.rail_min) {
      for (const double along : {0.0, crane.bridge_length}) {
        const Vec3 base = crane.bridge_origin + along * crane.bridge_direction + lift + Vec3(0, 0, 0.2);
        vtkActor* rail = addActor(moving_props_,
                                  tube(base + crane.rail_min * crane.rail_direction,
                                       base + crane.rail_max * crane.rail_direction, 0.1, 4),
                                  ref);
        set_color(rail, 0.25, 0.25, 0.3);
      }
    }
  }

  // Bases as boxes spanning their exit points, exit points as spheres.
  for (std::size_t b = 0; b < cell_.bases.size(); ++b) {
    const auto& base = cell_.bases[b];
    const model::Crane* crane = cell_.find_crane(base.crane);
    if (!crane) continue;
    double lo = 0.0, hi = 0.0;
    for (const auto& e : base.exit_points) {
      lo = std::min(lo, e.offset.x());
      hi = std::max(hi, e.offset.x());
    }
    const Vec3 reference = base_reference_point(cell_, b, r_);
    const Vec3 center = reference + 0.5 * (lo + hi) * crane->bridge_direction + Vec3(0, 0, 0.25);
    auto body = box(Vec3(hi - lo + 0.6, 0.7, 0.4));
    vtkNew<vtkMatrix4x4> frame;
    const Vec3 up = crane->bridge_direction.cross(crane->rail_direction).normalized();
    for (int row = 0; row < 3; ++row) {
      frame->SetElement(row, 0, crane->bridge_direction[row]);
      frame->SetElement(row, 1, crane->rail_direction[row]);
      frame->SetElement(row, 2, up[row]);
      frame->SetElement(row, 3, center[row]);
    }
    vtkNew<vtkTransform> t;
    t->SetMatrix(frame);
    body->SetUserTransform(t);
    vtkActor* actor = addActor(moving_props_, body, {ElementKind::Base, base.id});
    set_color(actor, 0.2, 0.45, 0.75);
    for (std::size_t e = 0; e < base.exit_points.size(); ++e) {
      vtkActor* point = addActor(moving_props_, sphere(exit_point_world(cell_, b, e, r_), kExitPointRadius),
                                 {ElementKind::ExitPoint, base.exit_points[e].id});
      set_color(point, 0.1, 0.1, 0.1);
    }
  }

  // Platform: its shape, frame axes and anchors, placed at the pose.
  {
    const ElementRef ref{ElementKind::Platform, {}};
    const auto t = placement(pose_.position, pose_.angles);
    vtkSmartPointer<vtkActor> body;
    if (const auto* b = std::get_if<model::BoxShape>(&cell_.platform.shape)) {
      body = box(b->size);
      auto local = vtkSmartPointer<vtkTransform>::New();
      local->PostMultiply();
      local->Identity();
      local->Concatenate(placement(b->center, b->rotation));
      local->Concatenate(t);
      body->SetUserTransform(local);
    } else if (const auto* m = std::get_if<model::MeshShape>(&cell_.platform.shape)) {
      std::filesystem::path file(m->path);
      if (file.is_relative() && !base_dir_.empty()) file = base_dir_ / file;
      body = mesh_actor(file);
      if (body) {
        auto local = vtkSmartPointer<vtkTransform>::New();
        local->PostMultiply();
        local->Scale(m->scale, m->scale, m->scale);
        local->Concatenate(placement(m->translation, m->rotation));
        local->Concatenate(t);
        body->SetUserTransform(local);
      }
    }
    if (vtkActor* a = addActor(moving_props_, body, ref)) {
      set_color(a, kPlatformColor);
      a->GetProperty()->SetAmbient(0.35);
    }
    const double axis_colors[3][3] = {{0.85, 0.1, 0.1}, {0.1, 0.7, 0.1}, {0.1, 0.2, 0.9}};
    const auto rotation = compute::rotation_matrix(pose_.angles);
    for (int k = 0; k < 3; ++k) {
      const Vec3 tip = pose_.position + rotation.col(k) * 1.4;
      vtkActor* axis = addActor(moving_props_, tube(pose_.position, tip, 0.03, 8), ref);
      set_color(axis, axis_colors[k]);
    }
    for (const auto& anchor : cell_.platform.anchors) {
      vtkActor* a = addActor(moving_props_, sphere(anchor_world(anchor, pose_), kAnchorRadius),
                             {ElementKind::Anchor, anchor.id});
      set_color(a, 0.15, 0.15, 0.15);
    }
  }

  // Cables, coloured by tension, straight or as their catenary curves.
  double low = std::numeric_limits<double>::infinity(), high = 0.0;
  for (std::size_t i = 0; i < eval_.tension_min.size(); ++i) {
    low = std::min(low, eval_.tension_min[i]);
    high = std::max(high, eval_.tension_max[i]);
  }
  if (!(high > low)) {
    low = 0.0;
    high = 1.0;
  }
  tension_colors_->SetTableRange(low, high);
  color_bar_->SetVisibility(eval_.status == PoseEvaluation::Status::Feasible);

  std::array<compute::CatenarySolution, compute::kMaxCables> catenaries;
  const bool catenary = solveCatenaries(catenaries);
  contacts_.clear();
  std::vector<bool> interfering_cable(cell_.cables.size(), false);
  std::vector<bool> interfering_obstacle(cell_.building.obstacles.size(), false);
  if (geometry_ && interference_ && geometry_->cable_count() == static_cast<int>(cell_.cables.size()) &&
      r_.size() == geometry_->parameter_count()) {
    try {
      contacts_ = interference_->check(compute::cable_chords(*geometry_, r_, pose_), pose_).contacts;
    } catch (const std::exception&) {
      contacts_.clear();
    }
    for (const auto& contact : contacts_) {
      const auto mark_cable = [&](int i) {
        if (i >= 0 && static_cast<std::size_t>(i) < interfering_cable.size())
          interfering_cable[static_cast<std::size_t>(i)] = true;
      };
      switch (contact.kind) {
        case compute::ContactKind::CableCable:
          mark_cable(contact.first);
          mark_cable(contact.second);
          break;
        case compute::ContactKind::CablePlatform:
          mark_cable(contact.first);
          break;
        case compute::ContactKind::CableObstacle:
          mark_cable(contact.first);
          [[fallthrough]];
        case compute::ContactKind::PlatformObstacle:
          if (contact.second >= 0 && static_cast<std::size_t>(contact.second) < interfering_obstacle.size())
            interfering_obstacle[static_cast<std::size_t>(contact.second)] = true;
          break;
        case compute::ContactKind::PlatformOutside:
          break;
      }
      vtkActor* marker = addActor(moving_props_, sphere(contact.point, 0.16), {});
      set_color(marker, kInterferenceColor);
    }
  }
  for (auto& prop : static_props_) {
    const ElementRef ref = elementOf(prop);
    if (ref.kind != ElementKind::Obstacle) continue;
    auto* actor = vtkActor::SafeDownCast(prop);
    for (std::size_t o = 0; o < cell_.building.obstacles.size() && actor; ++o) {
      if (cell_.building.obstacles[o].id != ref.id) continue;
      if (interfering_obstacle[o]) {
        set_color(actor, kInterferenceColor);
      } else {
        set_color(actor, 0.55, 0.45, 0.4);
      }
    }
  }

  cable_curves_.clear();
  for (std::size_t i = 0; i < cell_.cables.size(); ++i) {
    const auto& cable = cell_.cables[i];
    Vec3 a = Vec3::Zero(), b = Vec3::Zero();
    bool placed = false;
    for (std::size_t base = 0; base < cell_.bases.size() && !placed; ++base) {
      const auto& points = cell_.bases[base].exit_points;
      for (std::size_t e = 0; e < points.size(); ++e) {
        if (points[e].id == cable.exit_point) {
          a = exit_point_world(cell_, base, e, r_);
          placed = true;
          break;
        }
      }
    }
    const model::Anchor* anchor = cell_.find_anchor(cable.anchor);
    if (!placed || !anchor) {
      cable_ends_.push_back(Vec3::Zero());
      cable_ends_.push_back(Vec3::Zero());
      cable_curves_.emplace_back();
      cable_colors_.push_back({kNotComputedColor[0], kNotComputedColor[1], kNotComputedColor[2]});
      continue;
    }
    b = anchor_world(*anchor, pose_);
    cable_ends_.push_back(a);
    cable_ends_.push_back(b);
    std::vector<Vec3> curve{a, b};
    const auto& solution = catenaries[i];
    if (catenary && i < static_cast<std::size_t>(compute::kMaxCables) && solution.converged &&
        !solution.slack) {
      const auto& properties = geometry_->cable(static_cast<int>(i));
      const auto points =
          compute::catenary_points(solution, properties.weight_per_length,
                                   properties.young_modulus * properties.area, kCatenaryDrawPoints);
      // The curve's plane: x horizontal from A towards B, z up; a vertical chord has x = 0.
      Vec3 horizontal(b.x() - a.x(), b.y() - a.y(), 0.0);
      horizontal = horizontal.norm() > 0 ? Vec3(horizontal.normalized()) : Vec3::UnitX();
      curve.clear();
      for (const auto& p : points) curve.push_back(a + p.x * horizontal + p.z * Vec3::UnitZ());
      // The solution ends at B to ~1e-11; the drawn end is snapped to the anchor sphere.
      curve.back() = b;
    }
    std::array<double, 3> rgb{kNotComputedColor[0], kNotComputedColor[1], kNotComputedColor[2]};
    if (interfering_cable[i]) {
      rgb = {kInterferenceColor[0], kInterferenceColor[1], kInterferenceColor[2]};
    } else if (eval_.status == PoseEvaluation::Status::Feasible && i < eval_.tension.size()) {
      tension_colors_->GetColor(eval_.tension[i], rgb.data());
    } else if (eval_.status == PoseEvaluation::Status::Infeasible) {
      rgb = {kInfeasibleColor[0], kInfeasibleColor[1], kInfeasibleColor[2]};
    }
    cable_colors_.push_back(rgb);
    auto drawn = curve.size() == 2 ? tube(a, b, kCableRadius, 12) : tube(curve, kCableRadius, 12);
    cable_curves_.push_back(std::move(curve));
    vtkActor* actor = addActor(moving_props_, drawn, {ElementKind::Cable, cable.id});
    set_color(actor, rgb.data());
    actor->GetProperty()->SetAmbient(0.3);
  }

  const char* status = eval_.status == PoseEvaluation::Status::Feasible     ? "Tensions: "
                       : eval_.status == PoseEvaluation::Status::Infeasible ? "Tensions infeasible: "
                                                                            : "Tensions not computed: ";
  std::string text = std::string(status) + eval_.message.toStdString();
  if (!contacts_.empty()) text += "; interference: " + std::to_string(contacts_.size()) + " contact(s)";
  status_text_->SetInput(text.c_str());
}

void CellScene::setBounds(const compute::ParameterVector& lower, const compute::ParameterVector& upper,
                          bool stale) {
  bounds_lower_ = lower;
  bounds_upper_ = upper;
  bounds_stale_ = stale;
  buildBounds();
}

void CellScene::clearBounds() {
  bounds_lower_.resize(0);
  bounds_upper_.resize(0);
  buildBounds();
}

void CellScene::setOptimum(const compute::ParameterVector& r_opt, bool stale) {
  optimum_ = r_opt;
  optimum_stale_ = stale;
  buildBounds();
}

void CellScene::clearOptimum() {
  optimum_.resize(0);
  buildBounds();
}

std::optional<std::pair<Vec3, Vec3>> CellScene::driveLine(const model::Drive& drive) const {
  if (drive.target == model::Drive::Target::Base) {
    const model::MobileBase* base = cell_.find_base(drive.id);
    if (!base) return std::nullopt;
    for (std::size_t c = 0; c < cell_.cranes.size(); ++c) {
      if (cell_.cranes[c].id == base->crane)
        return std::pair{bridge_start(cell_, c, r_), model::bridge_axis(cell_.cranes[c])};
    }
    return std::nullopt;
  }
  const model::Crane* crane = cell_.find_crane(drive.id);
  if (!crane) return std::nullopt;
  return std::pair{crane->bridge_origin, model::rail_axis(*crane)};
}

Vec3 CellScene::overlayPoint(const model::Drive& drive, const std::pair<Vec3, Vec3>& line, double value) {
  return line.first + model::drive_coordinate(drive, value) * line.second + Vec3(0, 0, kBoundsLift);
}

void CellScene::buildBounds() {
  clearGroup(bounds_props_);
  optimum_markers_.clear();
  const bool bounds = bounds_lower_.size() > 0 && bounds_lower_.size() == bounds_upper_.size();
  for (std::size_t k = 0; k < cell_.parameters.size(); ++k) {
    const auto& parameter = cell_.parameters[k];
    const auto K = static_cast<Eigen::Index>(k);
    const ElementRef ref{ElementKind::Parameter, parameter.id};
    for (const auto& drive : parameter.drives) {
      const auto line = driveLine(drive);
      if (!line) continue;
      if (bounds && K < bounds_lower_.size()) {
        const Vec3 a = overlayPoint(drive, *line, bounds_lower_[K]);
        const Vec3 b = overlayPoint(drive, *line, bounds_upper_[K]);
        vtkActor* interval = addActor(bounds_props_, tube(a, b, 0.12, 12), ref);
        if (bounds_stale_) {
          set_color(interval, 0.6, 0.6, 0.6, 0.8);
        } else {
          set_color(interval, 0.1, 0.75, 0.25);
        }
        const double value = K < r_.size() ? r_[K] : parameter.initial;
        vtkActor* dot = addActor(bounds_props_, sphere(overlayPoint(drive, *line, value), 0.22), ref);
        set_color(dot, 0.95, 0.2, 0.6);
      }
      if (K < optimum_.size() && std::isfinite(optimum_[K])) {
        // A slab across the interval, taller than the pink dot of the current r so both show
        // when r sits at r_opt.
        const Vec3 at = overlayPoint(drive, *line, optimum_[K]);
        Vec3 across = Vec3::UnitZ().cross(line->second);
        across = across.norm() > 1e-9 ? Vec3(across.normalized()) : Vec3::UnitX();
        vtkNew<vtkCubeSource> source;
        source->SetCenter(at.data());
        source->SetXLength(0.12);
        source->SetYLength(kOptimumMarkerWidth);
        source->SetZLength(kOptimumMarkerHeight);
        vtkSmartPointer<vtkActor> slab = actor_for(source->GetOutputPort());
        // Turn the slab's x onto the axis about its centre.
        auto turn = vtkSmartPointer<vtkTransform>::New();
        turn->Translate(at.data());
        vtkNew<vtkMatrix4x4> m;
        for (int r = 0; r < 3; ++r) {
          m->SetElement(r, 0, line->second[r]);
          m->SetElement(r, 1, across[r]);
          m->SetElement(r, 2, r == 2 ? 1.0 : 0.0);
        }
        turn->Concatenate(m);
        turn->Translate((-at).eval().data());
        slab->SetUserTransform(turn);
        vtkActor* marker = addActor(bounds_props_, slab, ref);
        if (optimum_stale_) {
          set_color(marker, kStaleOptimumColor);
        } else {
          set_color(marker, kOptimumColor);
        }
        marker->GetProperty()->SetAmbient(0.4);
        optimum_markers_.push_back(at);
      }
    }
  }
}

void CellScene::setSelection(const ElementRef& ref) {
  selection_ = ref;
  updateHighlight();
}

std::optional<std::array<Vec3, 2>> CellScene::elementBounds(const ElementRef& ref) const {
  if (!ref.valid()) return std::nullopt;
  double bounds[6] = {VTK_DOUBLE_MAX, VTK_DOUBLE_MIN, VTK_DOUBLE_MAX,
                      VTK_DOUBLE_MIN, VTK_DOUBLE_MAX, VTK_DOUBLE_MIN};
  bool found = false;
  for (const auto& [prop, element] : elements_) {
    if (element != ref) continue;
    auto* actor = vtkActor::SafeDownCast(prop);
    if (!actor) continue;
    const double* b = actor->GetBounds();
    for (int k = 0; k < 3; ++k) {
      bounds[2 * k] = std::min(bounds[2 * k], b[2 * k]);
      bounds[2 * k + 1] = std::max(bounds[2 * k + 1], b[2 * k + 1]);
    }
    found = true;
  }
  if (!found) return std::nullopt;
  return std::array<Vec3, 2>{Vec3(bounds[0], bounds[2], bounds[4]), Vec3(bounds[1], bounds[3], bounds[5])};
}

void CellScene::updateHighlight() {
  const auto bounds = elementBounds(selection_);
  if (!bounds) {
    highlight_->VisibilityOff();
    return;
  }
  const double pad = 0.08;
  const Vec3 lo = (*bounds)[0] - Vec3::Constant(pad), hi = (*bounds)[1] + Vec3::Constant(pad);
  highlight_source_->SetBounds(lo.x(), hi.x(), lo.y(), hi.y(), lo.z(), hi.z());
  highlight_->VisibilityOn();
}

ElementRef CellScene::pick(int display_x, int display_y) {
  vtkNew<vtkCellPicker> picker;
  picker->SetTolerance(0.004);
  last_pick_point_.reset();
  if (!picker->Pick(display_x, display_y, 0.0, renderer_)) return {};
  const double* p = picker->GetPickPosition();
  last_pick_point_ = Vec3(p[0], p[1], p[2]);
  return elementOf(picker->GetViewProp());
}

std::optional<std::array<Vec3, 2>> CellScene::viewRay(double display_x, double display_y) const {
  if (!renderer_->GetRenderWindow()) return std::nullopt;
  double near_point[4], far_point[4];
  vtkInteractorObserver::ComputeDisplayToWorld(renderer_, display_x, display_y, 0.0, near_point);
  vtkInteractorObserver::ComputeDisplayToWorld(renderer_, display_x, display_y, 1.0, far_point);
  const Vec3 a(near_point[0], near_point[1], near_point[2]), b(far_point[0], far_point[1], far_point[2]);
  if (!a.allFinite() || !b.allFinite() || (b - a).norm() == 0) return std::nullopt;
  return std::array<Vec3, 2>{a, b - a};
}

ElementRef CellScene::elementOf(vtkProp* prop) const {
  const auto it = elements_.find(prop);
  return it == elements_.end() ? ElementRef{} : it->second;
}

void CellScene::setCameraView(CameraView view) {
  vtkCamera* camera = renderer_->GetActiveCamera();
  const Vec3 center = cell_.building.min_corner + 0.5 * cell_.building.size;
  Vec3 direction = Vec3(1, -1.4, 0.9).normalized();
  Vec3 up = Vec3::UnitZ();
  switch (view) {
    case CameraView::Top:
      direction = Vec3::UnitZ();
      up = Vec3::UnitY();
      break;
    case CameraView::Front:
      direction = -Vec3::UnitY();
      break;
    case CameraView::Side:
      direction = Vec3::UnitX();
      break;
    case CameraView::Iso:
      break;
  }
  const double distance = std::max(1.0, cell_.building.size.norm()) * 2.0;
  const Vec3 position = center + direction * distance;
  camera->SetFocalPoint(center.data());
  camera->SetPosition(position.data());
  camera->SetViewUp(up.data());
  fitAll();
}

void CellScene::fitAll() {
  // Fit the building, not the colour bar or text.
  const Vec3 lo = cell_.building.min_corner, hi = cell_.building.max_corner();
  double bounds[6] = {lo.x(), hi.x(), lo.y(), hi.y(), lo.z(), hi.z() + 0.6};
  renderer_->ResetCamera(bounds);
  renderer_->GetActiveCamera()->Zoom(1.15);
  renderer_->ResetCameraClippingRange();
}

std::optional<std::array<double, 2>> CellScene::project(const Vec3& world) const {
  if (!renderer_->GetRenderWindow()) return std::nullopt;
  vtkNew<vtkCoordinate> coordinate;
  coordinate->SetCoordinateSystemToWorld();
  coordinate->SetValue(world.x(), world.y(), world.z());
  const double* d = coordinate->GetComputedDoubleDisplayValue(renderer_);
  return std::array<double, 2>{d[0], d[1]};
}

Vec3 CellScene::cableMidpoint(std::size_t cable) const {
  if (cable < cable_curves_.size() && cable_curves_[cable].size() > 2) {
    return cable_curves_[cable][cable_curves_[cable].size() / 2];
  }
  if (2 * cable + 1 >= cable_ends_.size()) return Vec3::Zero();
  return 0.5 * (cable_ends_[2 * cable] + cable_ends_[2 * cable + 1]);
}

bool CellScene::solveCatenaries(std::array<compute::CatenarySolution, compute::kMaxCables>& solutions) const {
  if (cell_.analysis.cable_model != model::CableModel::Catenary || !geometry_) return false;
  if (eval_.status != PoseEvaluation::Status::Feasible) return false;
  const int n = geometry_->cable_count();
  if (n != static_cast<int>(cell_.cables.size()) || eval_.tension.size() != cell_.cables.size() ||
      r_.size() != geometry_->parameter_count())
    return false;
  try {
    const auto chords = compute::cable_chords(*geometry_, r_, pose_);
    compute::CableVector tension(n);
    for (int i = 0; i < n; ++i) tension[i] = eval_.tension[static_cast<std::size_t>(i)];
    (void)compute::cable_state(*geometry_, chords, tension, model::CableModel::Catenary, &solutions);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

double CellScene::colorBarMin() const { return tension_colors_->GetTableRange()[0]; }
double CellScene::colorBarMax() const { return tension_colors_->GetTableRange()[1]; }

}  // namespace cablecell::widgets
