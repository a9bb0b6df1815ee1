#include "embree_ray_batches.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace skydome {

namespace {

RTCIntersectContext MakeContext(bool coherent) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags =
      coherent ? RTC_INTERSECT_CONTEXT_FLAG_COHERENT : RTC_INTERSECT_CONTEXT_FLAG_INCOHERENT;
  return context;
}

// Packet types and entry points by width, so one template serves 16 and 8.
template <int N>
struct Packet;
template <>
struct Packet<16> {
  using RayHit = RTCRayHit16;
  using RayOnly = RTCRay16;
  static void Intersect(const int* valid, RTCScene s, RTCIntersectContext* c, RayHit* r) {
    rtcIntersect16(valid, s, c, r);
  }
  static void Occluded(const int* valid, RTCScene s, RTCIntersectContext* c, RayOnly* r) {
    rtcOccluded16(valid, s, c, r);
  }
};
template <>
struct Packet<8> {
  using RayHit = RTCRayHit8;
  using RayOnly = RTCRay8;
  static void Intersect(const int* valid, RTCScene s, RTCIntersectContext* c, RayHit* r) {
    rtcIntersect8(valid, s, c, r);
  }
  static void Occluded(const int* valid, RTCScene s, RTCIntersectContext* c, RayOnly* r) {
    rtcOccluded8(valid, s, c, r);
  }
};

template <typename PacketRay>
void FillLane(PacketRay& p, int lane, const LocalRay& r) {
  p.org_x[lane] = r.org[0];
  p.org_y[lane] = r.org[1];
  p.org_z[lane] = r.org[2];
  p.tnear[lane] = r.t_near;
  p.dir_x[lane] = r.dir[0];
  p.dir_y[lane] = r.dir[1];
  p.dir_z[lane] = r.dir[2];
  p.time[lane] = 0.0f;
  p.tfar[lane] = r.t_far;
  p.mask[lane] = 0xFFFFFFFFu;
  p.id[lane] = static_cast<unsigned>(lane);
  p.flags[lane] = 0;
}

void FillRay(RTCRay& p, const LocalRay& r) {
  p.org_x = r.org[0];
  p.org_y = r.org[1];
  p.org_z = r.org[2];
  p.tnear = r.t_near;
  p.dir_x = r.dir[0];
  p.dir_y = r.dir[1];
  p.dir_z = r.dir[2];
  p.time = 0.0f;
  p.tfar = r.t_far;
  p.mask = 0xFFFFFFFFu;
  p.id = 0;
  p.flags = 0;
}

template <int N>
void IntersectPackets(const RayScene::Impl& scene, RTCIntersectContext& context,
                      std::span<const LocalRay> rays, std::span<Hit> hits) {
  using P = Packet<N>;
  alignas(64) typename P::RayHit packet;
  alignas(64) int valid[N];
  for (std::size_t start = 0; start < rays.size(); start += N) {
    const int count = static_cast<int>(std::min<std::size_t>(N, rays.size() - start));
    bool any_active = false;
    for (int lane = 0; lane < N; ++lane) {
      const bool in_range = lane < count;
      const bool active = in_range && rays[start + lane].active;
      valid[lane] = active ? -1 : 0;
      any_active |= active;
      if (active) FillLane(packet.ray, lane, rays[start + lane]);
      packet.hit.geomID[lane] = RTC_INVALID_GEOMETRY_ID;
      packet.hit.instID[0][lane] = RTC_INVALID_GEOMETRY_ID;
    }
    if (any_active) P::Intersect(valid, scene.scene, &context, &packet);
    for (int lane = 0; lane < count; ++lane) {
      Hit& out = hits[start + lane];
      out = Hit{};
      if (valid[lane] == 0 || packet.hit.geomID[lane] == RTC_INVALID_GEOMETRY_ID) continue;
      out = MakeHit(scene, rays[start + lane], packet.ray.tfar[lane], packet.hit.geomID[lane],
                    packet.hit.primID[lane], packet.hit.Ng_x[lane], packet.hit.Ng_y[lane],
                    packet.hit.Ng_z[lane]);
    }
  }
}

template <int N>
void OccludedPackets(const RayScene::Impl& scene, RTCIntersectContext& context,
                     std::span<const LocalRay> rays, std::span<std::uint8_t> occluded) {
  using P = Packet<N>;
  alignas(64) typename P::RayOnly packet;
  alignas(64) int valid[N];
  for (std::size_t start = 0; start < rays.size(); start += N) {
    const int count = static_cast<int>(std::min<std::size_t>(N, rays.size() - start));
    bool any_active = false;
    for (int lane = 0; lane < N; ++lane) {
      const bool active = lane < count && rays[start + lane].active;
      valid[lane] = active ? -1 : 0;
      any_active |= active;
      if (active) FillLane(packet, lane, rays[start + lane]);
    }
    if (any_active) P::Occluded(valid, scene.scene, &context, &packet);
    for (int lane = 0; lane < count; ++lane) {
      // Embree marks an occluded ray by setting its tfar to -inf.
      occluded[start + lane] = (valid[lane] != 0 && packet.tfar[lane] == -INFINITY) ? 1 : 0;
    }
  }
}

void IntersectSingle(const RayScene::Impl& scene, RTCIntersectContext& context,
                     std::span<const LocalRay> rays, std::span<Hit> hits) {
  RTCRayHit rh;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    hits[i] = Hit{};
    if (!rays[i].active) continue;
    FillRay(rh.ray, rays[i]);
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    rtcIntersect1(scene.scene, &context, &rh);
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
    hits[i] = MakeHit(scene, rays[i], rh.ray.tfar, rh.hit.geomID, rh.hit.primID, rh.hit.Ng_x,
                      rh.hit.Ng_y, rh.hit.Ng_z);
  }
}

void OccludedSingle(const RayScene::Impl& scene, RTCIntersectContext& context,
                    std::span<const LocalRay> rays, std::span<std::uint8_t> occluded) {
  RTCRay ray;
  for (std::size_t i = 0; i < rays.size(); ++i) {
    occluded[i] = 0;
    if (!rays[i].active) continue;
    FillRay(ray, rays[i]);
    rtcOccluded1(scene.scene, &context, &ray);
    occluded[i] = ray.tfar == -INFINITY ? 1 : 0;
  }
}

// Streams take only the active rays, compacted, so Embree never sees an empty interval.
std::vector<std::uint32_t> ActiveIndices(std::span<const LocalRay> rays) {
  std::vector<std::uint32_t> active;
  active.reserve(rays.size());
  for (std::size_t i = 0; i < rays.size(); ++i) {
    if (rays[i].active) active.push_back(static_cast<std::uint32_t>(i));
  }
  return active;
}

void IntersectStream(const RayScene::Impl& scene, RTCIntersectContext& context,
                     std::span<const LocalRay> rays, std::span<Hit> hits) {
  std::fill(hits.begin(), hits.end(), Hit{});
  const std::vector<std::uint32_t> active = ActiveIndices(rays);
  if (active.empty()) return;
  std::vector<RTCRayHit> stream(active.size());
  for (std::size_t k = 0; k < active.size(); ++k) {
    FillRay(stream[k].ray, rays[active[k]]);
    stream[k].hit.geomID = RTC_INVALID_GEOMETRY_ID;
    stream[k].hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  }
  rtcIntersect1M(scene.scene, &context, stream.data(), static_cast<unsigned>(stream.size()),
                 sizeof(RTCRayHit));
  for (std::size_t k = 0; k < active.size(); ++k) {
    const RTCRayHit& rh = stream[k];
    if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) continue;
    hits[active[k]] = MakeHit(scene, rays[active[k]], rh.ray.tfar, rh.hit.geomID, rh.hit.primID,
                              rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
  }
}

void OccludedStream(const RayScene::Impl& scene, RTCIntersectContext& context,
                    std::span<const LocalRay> rays, std::span<std::uint8_t> occluded) {
  std::fill(occluded.begin(), occluded.end(), std::uint8_t{0});
  const std::vector<std::uint32_t> active = ActiveIndices(rays);
  if (active.empty()) return;
  std::vector<RTCRay> stream(active.size());
  for (std::size_t k = 0; k < active.size(); ++k) FillRay(stream[k], rays[active[k]]);
  rtcOccluded1M(scene.scene, &context, stream.data(), static_cast<unsigned>(stream.size()),
                sizeof(RTCRay));
  for (std::size_t k = 0; k < active.size(); ++k) {
    occluded[active[k]] = stream[k].tfar == -INFINITY ? 1 : 0;
  }
}

}  // namespace

Hit MakeHit(const RayScene::Impl& scene, const LocalRay& ray, float t, std::uint32_t geom_id,
            std::uint32_t prim_id, float ng_x, float ng_y, float ng_z) {
  Hit hit;
  hit.distance_m = t;
  hit.geometry_id = geom_id;
  hit.primitive_id = prim_id;
  const SceneGeometryRecord& record = scene.geometries[geom_id];
  hit.cls = record.classes[prim_id];
  if (record.kind == SceneGeometryKind::kViewFacingDiscs) {
    hit.normal_enu = -Eigen::Vector3f(ray.dir[0], ray.dir[1], ray.dir[2]);
  } else {
    // Embree's triangle Ng already follows the right-hand rule (v1-v0)x(v2-v0) (the box tests
    // pin this); it is not unit length.
    hit.normal_enu = Eigen::Vector3f(ng_x, ng_y, ng_z).normalized();
  }
  return hit;
}

void IntersectBatch(const RayScene::Impl& scene, RayCastMode mode, bool coherent,
                    std::span<const LocalRay> rays, std::span<Hit> hits) {
  RTCIntersectContext context = MakeContext(coherent);
  switch (mode) {
    case RayCastMode::kPacket16:
      IntersectPackets<16>(scene, context, rays, hits);
      return;
    case RayCastMode::kPacket8:
      IntersectPackets<8>(scene, context, rays, hits);
      return;
    case RayCastMode::kStream:
      IntersectStream(scene, context, rays, hits);
      return;
    case RayCastMode::kSingleRay:
      IntersectSingle(scene, context, rays, hits);
      return;
  }
}

void OccludedBatch(const RayScene::Impl& scene, RayCastMode mode, bool coherent,
                   std::span<const LocalRay> rays, std::span<std::uint8_t> occluded) {
  RTCIntersectContext context = MakeContext(coherent);
  switch (mode) {
    case RayCastMode::kPacket16:
      OccludedPackets<16>(scene, context, rays, occluded);
      return;
    case RayCastMode::kPacket8:
      OccludedPackets<8>(scene, context, rays, occluded);
      return;
    case RayCastMode::kStream:
      OccludedStream(scene, context, rays, occluded);
      return;
    case RayCastMode::kSingleRay:
      OccludedSingle(scene, context, rays, occluded);
      return;
  }
}

}  // namespace skydome
