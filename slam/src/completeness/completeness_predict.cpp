// CompletenessMap::predict: the cells a candidate view would see, by ray casting the map's
// solids (no sensor depth), and each object's projected box.
#include <set>

#include "completeness_map_impl.hpp"

namespace activemap::slam::completeness {

std::vector<PredictedObjectView> CompletenessMap::predict(const ObjectMap& map, const Isometry3& T_world_camera,
                                                          const PinholeCamera& K) const {
  std::vector<PredictedObjectView> out;
  const CameraView view = make_camera_view(T_world_camera, K, map.table);
  if (!view.valid) return out;
  const SolidSet solids(map, view.T_camera_world, K);
  std::vector<VisibleCell> visible;
  std::set<int> done;
  for (const auto& o : map.objects) {
    if (!done.insert(o.id).second || !valid_object(o)) continue;
    PredictedObjectView pv;
    pv.object_id = o.id;
    if (!solid_image_box(o, view.T_camera_world, K, &pv.x1, &pv.y1, &pv.x2, &pv.y2)) continue;
    pv.in_view = true;
    // The object's grid as update() left it; when the map's solid differs from it (or it
    // has none yet), a grid laid on the map's solid with the old cells carried over.
    const auto it = impl_->grids.find(o.id);
    const SurfaceGrid* grid = nullptr;
    SurfaceGrid fresh;
    if (it != impl_->grids.end() && !solid_changed(it->second, o)) {
      grid = &it->second;
    } else {
      fresh = make_surface_grid(o, options_.cell_m);
      if (it != impl_->grids.end()) carry_over(it->second, fresh, options_.cell_m);
      grid = &fresh;
    }
    visible.clear();
    visible_cells(*grid, view, solids, options_, &visible);
    pv.visible_cells = static_cast<int>(visible.size());
    for (const auto& v : visible) pv.visible_entropy += grid->cells[v.index].entropy;
    out.push_back(pv);
  }
  return out;
}

}  // namespace activemap::slam::completeness
