// glTF 2.0 loading with tinygltf (Debian's libtinygltf.so holds the implementation and
// links stb_image, so TINYGLTF_IMPLEMENTATION is not defined here).
#include <tiny_gltf.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <limits>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <set>
#include <unordered_map>

#include "activemap/render/gltf_model.hpp"
#include "activemap/render/render_error.hpp"
#include "activemap/slam/io/image_header.hpp"
#include "activemap/slam/io/input_limits.hpp"
#include "activemap/slam/io/regular_file.hpp"

namespace activemap::render {

namespace {

constexpr int kModeTriangles = 4, kModeTriangleStrip = 5, kModeTriangleFan = 6;
constexpr size_t kMaxNodeDepth = 256;   // levels of the node hierarchy
constexpr int kMaxTextureSide = 16384;  // px

class Reader {
 public:
  Reader(const tinygltf::Model& m, std::string file) : m_(m), file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& what) const { throw RenderError(file_ + ": " + what); }

  const tinygltf::Accessor& accessor(int index, const std::string& what) const {
    if (index < 0 || index >= static_cast<int>(m_.accessors.size()))
      fail(what + " names accessor " + std::to_string(index) + ", but the file has " +
           std::to_string(m_.accessors.size()));
    return m_.accessors[static_cast<size_t>(index)];
  }

  // Reads `count` elements of `components` numbers each as floats (normalised integers
  // mapped to [0, 1]).
  std::vector<float> floats(int index, int components, const std::string& what) const {
    const tinygltf::Accessor& a = accessor(index, what);
    const int have = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
    if (have != components)
      fail(what + ": accessor " + std::to_string(index) + " has " + std::to_string(have) +
           " components, expected " + std::to_string(components));
    if (a.sparse.isSparse) fail(what + ": sparse accessors are not supported");
    if (a.bufferView < 0) {  // all zeros by the glTF rules
      if (a.count > slam::io::kMaxModelVertices)
        fail(what + ": accessor " + std::to_string(index) + " claims " + std::to_string(a.count) +
             " elements, more than the limit of " + std::to_string(slam::io::kMaxModelVertices));
      return std::vector<float>(a.count * static_cast<size_t>(components), 0.0f);
    }
    const uint8_t* base = nullptr;
    size_t stride = 0;
    locate(a, index, what, &base, &stride);  // the count fits the buffer: safe to allocate
    std::vector<float> out(a.count * static_cast<size_t>(components), 0.0f);
    const int cs = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
    for (size_t i = 0; i < a.count; ++i) {
      const uint8_t* e = base + i * stride;
      for (int c = 0; c < components; ++c) {
        const uint8_t* p = e + c * cs;
        float v = 0.0f;
        switch (a.componentType) {
          case TINYGLTF_COMPONENT_TYPE_FLOAT: std::memcpy(&v, p, 4); break;
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: v = *p / (a.normalized ? 255.0f : 1.0f); break;
          case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
            uint16_t u;
            std::memcpy(&u, p, 2);
            v = u / (a.normalized ? 65535.0f : 1.0f);
            break;
          }
          case TINYGLTF_COMPONENT_TYPE_BYTE: v = std::max(*reinterpret_cast<const int8_t*>(p) / (a.normalized ? 127.0f : 1.0f), -1.0f); break;
          case TINYGLTF_COMPONENT_TYPE_SHORT: {
            int16_t s;
            std::memcpy(&s, p, 2);
            v = a.normalized ? std::max(s / 32767.0f, -1.0f) : s;
            break;
          }
          default: fail(what + ": unsupported component type " + std::to_string(a.componentType));
        }
        if (!std::isfinite(v)) fail(what + ": accessor " + std::to_string(index) + " holds a non-finite number");
        out[i * static_cast<size_t>(components) + static_cast<size_t>(c)] = v;
      }
    }
    return out;
  }

  std::vector<uint32_t> indices(int index, const std::string& what) const {
    const tinygltf::Accessor& a = accessor(index, what);
    if (a.type != TINYGLTF_TYPE_SCALAR) fail(what + ": index accessor is not SCALAR");
    if (a.sparse.isSparse || a.bufferView < 0) fail(what + ": index accessor has no buffer view");
    const uint8_t* base = nullptr;
    size_t stride = 0;
    locate(a, index, what, &base, &stride);
    std::vector<uint32_t> out(a.count);
    for (size_t i = 0; i < a.count; ++i) {
      const uint8_t* p = base + i * stride;
      switch (a.componentType) {
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: out[i] = *p; break;
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
          uint16_t u;
          std::memcpy(&u, p, 2);
          out[i] = u;
          break;
        }
        case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: std::memcpy(&out[i], p, 4); break;
        default: fail(what + ": index component type " + std::to_string(a.componentType) + " is not an unsigned integer");
      }
    }
    return out;
  }

 private:
  void locate(const tinygltf::Accessor& a, int index, const std::string& what, const uint8_t** base,
              size_t* stride) const {
    if (a.bufferView >= static_cast<int>(m_.bufferViews.size()))
      fail(what + ": accessor " + std::to_string(index) + " names buffer view " + std::to_string(a.bufferView) +
           ", which does not exist");
    const tinygltf::BufferView& bv = m_.bufferViews[static_cast<size_t>(a.bufferView)];
    if (bv.buffer < 0 || bv.buffer >= static_cast<int>(m_.buffers.size()))
      fail(what + ": buffer view " + std::to_string(a.bufferView) + " names buffer " + std::to_string(bv.buffer) +
           ", which does not exist");
    const tinygltf::Buffer& b = m_.buffers[static_cast<size_t>(bv.buffer)];
    const int cs = tinygltf::GetComponentSizeInBytes(static_cast<uint32_t>(a.componentType));
    const int nc = tinygltf::GetNumComponentsInType(static_cast<uint32_t>(a.type));
    if (cs <= 0 || nc <= 0) fail(what + ": accessor " + std::to_string(index) + " has a bad type");
    const size_t elem = static_cast<size_t>(cs) * static_cast<size_t>(nc);
    *stride = bv.byteStride ? bv.byteStride : elem;
    // Every number below is bounded by the buffer's size (at most kMaxModelFileBytes) before
    // it is multiplied, so a file that claims 1e9 elements is an error, not an overflow.
    const size_t have = b.data.size();
    if (*stride > 256 || *stride < elem)
      fail(what + ": buffer view " + std::to_string(a.bufferView) + " has byteStride " + std::to_string(*stride) +
           ", expected " + std::to_string(elem) + " to 252 bytes");
    if (a.count > have || bv.byteOffset > have || a.byteOffset > have || bv.byteLength > have)
      fail(what + ": accessor " + std::to_string(index) + " claims " + std::to_string(a.count) +
           " elements at offset " + std::to_string(bv.byteOffset) + " + " + std::to_string(a.byteOffset) +
           ", but buffer " + std::to_string(bv.buffer) + " holds " + std::to_string(have) + " bytes");
    const size_t start = bv.byteOffset + a.byteOffset;
    const size_t need = a.count == 0 ? 0 : (a.count - 1) * *stride + elem;
    if (a.byteOffset + need > bv.byteLength || start + need > b.data.size())
      fail(what + ": accessor " + std::to_string(index) + " reads past the end of buffer " + std::to_string(bv.buffer) +
           " (" + std::to_string(start + need) + " > " + std::to_string(b.data.size()) + " bytes)");
    *base = b.data.data() + start;
  }

  const tinygltf::Model& m_;
  std::string file_;
};

Eigen::Matrix4d node_matrix(const tinygltf::Node& n) {
  Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
  if (n.matrix.size() == 16) {
    for (int c = 0; c < 4; ++c)
      for (int r = 0; r < 4; ++r) M(r, c) = n.matrix[static_cast<size_t>(c * 4 + r)];  // column-major
    return M;
  }
  if (n.translation.size() == 3) M.block<3, 1>(0, 3) = Eigen::Vector3d(n.translation[0], n.translation[1], n.translation[2]);
  Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
  if (n.rotation.size() == 4)
    R = Eigen::Quaterniond(n.rotation[3], n.rotation[0], n.rotation[1], n.rotation[2]).normalized().toRotationMatrix();
  Eigen::Matrix3d S = Eigen::Matrix3d::Identity();
  if (n.scale.size() == 3) S = Eigen::Vector3d(n.scale[0], n.scale[1], n.scale[2]).asDiagonal();
  M.topLeftCorner<3, 3>() = R * S;
  return M;
}

// KHR_texture_transform of a texture reference: uv' = T(offset) R(rotation) S(scale) uv.
Eigen::Matrix3f texture_transform(const tinygltf::TextureInfo& info) {
  Eigen::Matrix3f M = Eigen::Matrix3f::Identity();
  const auto it = info.extensions.find("KHR_texture_transform");
  if (it == info.extensions.end()) return M;
  const tinygltf::Value& v = it->second;
  auto pair = [&](const char* key, float dx, float dy) {
    Eigen::Vector2f out(dx, dy);
    if (v.Has(key) && v.Get(key).IsArray() && v.Get(key).ArrayLen() == 2)
      out = {static_cast<float>(v.Get(key).Get(0).GetNumberAsDouble()),
             static_cast<float>(v.Get(key).Get(1).GetNumberAsDouble())};
    return out;
  };
  const Eigen::Vector2f offset = pair("offset", 0, 0), scale = pair("scale", 1, 1);
  const float rot = v.Has("rotation") ? static_cast<float>(v.Get("rotation").GetNumberAsDouble()) : 0.0f;
  Eigen::Matrix3f T = Eigen::Matrix3f::Identity(), R = Eigen::Matrix3f::Identity(), S = Eigen::Matrix3f::Identity();
  T(0, 2) = offset.x();
  T(1, 2) = offset.y();
  R << std::cos(rot), std::sin(rot), 0, -std::sin(rot), std::cos(rot), 0, 0, 0, 1;
  S(0, 0) = scale.x();
  S(1, 1) = scale.y();
  return T * R * S;
}

cv::Mat image_to_bgr(const tinygltf::Image& img, const std::string& file, int index) {
  if (img.image.empty() || img.width <= 0 || img.height <= 0)
    throw RenderError(file + ": image " + std::to_string(index) + " (" + (img.uri.empty() ? img.name : img.uri) +
                      ") could not be loaded");
  if (img.bits != 8)
    throw RenderError(file + ": image " + std::to_string(index) + " has " + std::to_string(img.bits) +
                      "-bit channels; only 8-bit images are supported");
  const int c = img.component;
  if (c < 1 || c > 4) throw RenderError(file + ": image " + std::to_string(index) + " has " + std::to_string(c) + " channels");
  if (img.image.size() < static_cast<size_t>(img.width) * img.height * c)
    throw RenderError(file + ": image " + std::to_string(index) + " holds fewer bytes than its size");
  cv::Mat src(img.height, img.width, CV_8UC(c), const_cast<unsigned char*>(img.image.data()));
  cv::Mat bgr;
  switch (c) {
    case 1: cv::cvtColor(src, bgr, cv::COLOR_GRAY2BGR); break;
    case 2: {
      std::vector<cv::Mat> ch;
      cv::split(src, ch);
      cv::cvtColor(ch[0], bgr, cv::COLOR_GRAY2BGR);
      break;
    }
    case 3: cv::cvtColor(src, bgr, cv::COLOR_RGB2BGR); break;
    default: cv::cvtColor(src, bgr, cv::COLOR_RGBA2BGR); break;
  }
  return bgr;
}

void add_flat_normals(MeshData* m) {
  m->normals.assign(m->positions.size(), Eigen::Vector3f::Zero());
  for (size_t t = 0; t + 2 < m->indices.size(); t += 3) {
    const uint32_t a = m->indices[t], b = m->indices[t + 1], c = m->indices[t + 2];
    const Eigen::Vector3f n = (m->positions[b] - m->positions[a]).cross(m->positions[c] - m->positions[a]);
    m->normals[a] += n;
    m->normals[b] += n;
    m->normals[c] += n;
  }
  for (auto& n : m->normals) n = n.norm() > 0 ? n.normalized() : Eigen::Vector3f::UnitZ();
}

}  // namespace

const std::vector<std::string>& supported_gltf_extensions() {
  static const std::vector<std::string> kSupported = {"KHR_texture_transform", "KHR_materials_unlit"};
  return kSupported;
}

size_t GltfModel::triangle_count() const {
  size_t n = 0;
  for (const auto& p : primitives) n += p.mesh.triangle_count();
  return n;
}

std::vector<Eigen::Vector3f> GltfModel::positions() const {
  std::vector<Eigen::Vector3f> out;
  for (const auto& p : primitives) out.insert(out.end(), p.mesh.positions.begin(), p.mesh.positions.end());
  return out;
}

namespace {

// tinygltf's file access for the buffers and images a .gltf names: regular files only,
// each within the model size limit, no shell expansion of the name.
bool gltf_file_exists(const std::string& file, void*) {
  return !slam::io::regular_file_problem(file, slam::io::kMaxModelFileBytes).has_value();
}
std::string gltf_expand_path(const std::string& file, void*) { return file; }
bool gltf_read_file(std::vector<unsigned char>* out, std::string* err, const std::string& file, void*) {
  try {
    const std::string bytes = slam::io::read_regular_file(file, slam::io::kMaxModelFileBytes, "a glTF buffer or image");
    out->assign(bytes.begin(), bytes.end());
    return true;
  } catch (const slam::io::FileInputError& e) {
    if (err) *err += std::string(e.what()) + "\n";
    return false;
  }
}
bool gltf_write_file(std::string* err, const std::string&, const std::vector<unsigned char>&, void*) {
  if (err) *err += "the glTF loader writes no files\n";
  return false;
}
// Images: decoded by OpenCV (libpng, libjpeg), not by tinygltf's stb_image (the fuzzer
// found a heap overflow in Debian's libstb on a corrupt PNG inside a GLB), after the
// header's size is checked against the limit. The result is 8-bit RGBA, as tinygltf's own
// loader gives.
//
// tinygltf 2.7 hands an image in a buffer view over as (buffer start + byteOffset,
// byteLength) without checking them against the buffer (the fuzzer's heap overflow), so
// `model` (the model being parsed, its buffers already read) is searched for the buffer
// the bytes lie in, and the span is checked against that buffer's end.
bool gltf_load_image(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                     const unsigned char* bytes, int size, void* model) {
  const std::string name = "image " + std::to_string(index);
  auto fail = [&](const std::string& why) {
    if (err) *err += why + "\n";
    return false;
  };
  const std::less_equal<const unsigned char*> at_or_before;
  for (const tinygltf::Buffer& b : static_cast<const tinygltf::Model*>(model)->buffers) {
    const unsigned char* begin = b.data.data();
    const unsigned char* end = begin + b.data.size();
    if (b.data.empty() || !at_or_before(begin, bytes) || !at_or_before(bytes, end)) continue;
    if (size < 0 || static_cast<size_t>(size) > static_cast<size_t>(end - bytes))
      return fail(name + ": its buffer view (" + std::to_string(size) + " bytes at offset " +
                  std::to_string(bytes - begin) + ") reaches past the end of its " + std::to_string(b.data.size()) +
                  "-byte buffer");
    break;
  }
  const std::string_view data(reinterpret_cast<const char*>(bytes), size > 0 ? static_cast<size_t>(size) : 0);
  if (!slam::io::is_png_or_jpeg(data)) return fail(name + ": not a PNG or JPEG image (the formats glTF allows)");
  if (auto problem = slam::io::image_size_problem(data, name, kMaxTextureSide)) return fail(*problem);
  cv::Mat bgr;
  try {
    const cv::Mat buffer(1, static_cast<int>(data.size()), CV_8U, const_cast<char*>(data.data()));
    bgr = data.empty() ? cv::Mat() : cv::imdecode(buffer, cv::IMREAD_COLOR);
  } catch (const cv::Exception& e) {
    return fail(name + ": cannot decode: " + e.what());
  }
  if (bgr.empty()) return fail(name + ": not a PNG or JPEG image that can be decoded");
  if (bgr.cols > kMaxTextureSide || bgr.rows > kMaxTextureSide)
    return fail(name + ": " + std::to_string(bgr.cols) + " x " + std::to_string(bgr.rows) +
                " px, more than the limit of " + std::to_string(kMaxTextureSide) + " px per side");
  cv::Mat rgba;
  cv::cvtColor(bgr, rgba, cv::COLOR_BGR2RGBA);
  image->width = rgba.cols;
  image->height = rgba.rows;
  image->component = 4;
  image->bits = 8;
  image->pixel_type = TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE;
  image->image.assign(rgba.data, rgba.data + rgba.total() * rgba.elemSize());
  return true;
}

}  // namespace

GltfModel load_gltf(const std::filesystem::path& path) {
  const std::string file = path.string();
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) throw RenderError(file + ": no such file");
  std::string ext = path.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext != ".glb" && ext != ".gltf") throw RenderError(file + ": not a glTF file (expected .gltf or .glb)");
  std::string bytes;
  try {
    bytes = slam::io::read_regular_file(path, slam::io::kMaxModelFileBytes, "a glTF model");
  } catch (const slam::io::FileInputError& e) {
    throw RenderError(e.what());
  }
  GltfModel model = load_gltf_from_memory(bytes, file, ext == ".glb", path.parent_path());
  model.file = path;
  return model;
}

GltfModel load_gltf_from_memory(const std::string& bytes, const std::string& file, bool binary,
                                const std::filesystem::path& base_dir) {
  tinygltf::TinyGLTF loader;
  loader.SetFsCallbacks({&gltf_file_exists, &gltf_expand_path, &gltf_read_file, &gltf_write_file, nullptr});
  tinygltf::Model m;
  loader.SetImageLoader(&gltf_load_image, &m);
  std::string err, warn;
  bool ok = false;
  if (bytes.size() > std::numeric_limits<unsigned int>::max())
    throw RenderError(file + ": " + std::to_string(bytes.size()) + " bytes, too large for a glTF model");
  const std::string dir = base_dir.empty() ? std::string(".") : base_dir.string();
  if (binary)
    ok = loader.LoadBinaryFromMemory(&m, &err, &warn, reinterpret_cast<const unsigned char*>(bytes.data()),
                                     static_cast<unsigned int>(bytes.size()), dir);
  else
    ok = loader.LoadASCIIFromString(&m, &err, &warn, bytes.data(), static_cast<unsigned int>(bytes.size()), dir);
  if (!ok || !err.empty()) {
    while (!err.empty() && (err.back() == '\n' || err.back() == '\r')) err.pop_back();
    std::replace(err.begin(), err.end(), '\n', ';');
    throw RenderError(file + ": " + (err.empty() ? std::string("tinygltf could not read the file") : err));
  }
  const auto& supported = supported_gltf_extensions();
  for (const std::string& e : m.extensionsRequired)
    if (std::find(supported.begin(), supported.end(), e) == supported.end())
      throw RenderError(file + ": requires the glTF extension " + e + ", which is not supported (supported: " +
                        "KHR_texture_transform, KHR_materials_unlit)");
  for (size_t i = 0; i < m.buffers.size(); ++i)
    if (m.buffers[i].data.empty() && m.buffers[i].uri.size())
      throw RenderError(file + ": buffer " + std::to_string(i) + " (" + m.buffers[i].uri + ") is missing or empty");

  Reader rd(m, file);
  GltfModel model;
  size_t vertices = 0;  // all primitives, counted against kMaxModelVertices
  std::unordered_map<int, int> texture_of_image;  // glTF image -> model.textures index

  auto add_primitive = [&](const tinygltf::Mesh& mesh, size_t pi, const Eigen::Matrix4d& M) {
    const tinygltf::Primitive& p = mesh.primitives[pi];
    const std::string what = "mesh '" + mesh.name + "' primitive " + std::to_string(pi);
    const int mode = p.mode < 0 ? kModeTriangles : p.mode;
    if (mode != kModeTriangles && mode != kModeTriangleStrip && mode != kModeTriangleFan) return;  // points, lines
    const auto pos_it = p.attributes.find("POSITION");
    if (pos_it == p.attributes.end()) rd.fail(what + " has no POSITION attribute");
    GltfPrimitive out;
    out.name = what;
    MeshData& md = out.mesh;
    if (model.primitives.size() >= slam::io::kMaxModelPrimitives)
      rd.fail("more than " + std::to_string(slam::io::kMaxModelPrimitives) +
              " primitives in the default scene (the limit)");
    const std::vector<float> pos = rd.floats(pos_it->second, 3, what + " POSITION");
    const size_t nv = pos.size() / 3;
    if (nv == 0) return;
    vertices += nv;
    if (vertices > slam::io::kMaxModelVertices)
      rd.fail("more than " + std::to_string(slam::io::kMaxModelVertices) +
              " vertices in the default scene (the limit; node instances count each time)");
    const Eigen::Matrix3d L = M.topLeftCorner<3, 3>();
    const Eigen::Matrix3d N = L.inverse().transpose();
    for (size_t i = 0; i < nv; ++i) {
      const Eigen::Vector4d q = M * Eigen::Vector4d(pos[3 * i], pos[3 * i + 1], pos[3 * i + 2], 1.0);
      md.positions.push_back(q.head<3>().cast<float>());
    }
    std::vector<uint32_t> raw;
    if (p.indices >= 0) {
      raw = rd.indices(p.indices, what + " indices");
      for (size_t i = 0; i < raw.size(); ++i)
        if (raw[i] >= nv)
          rd.fail(what + ": index " + std::to_string(raw[i]) + " at position " + std::to_string(i) +
                  " is out of range (the primitive has " + std::to_string(nv) + " vertices)");
    } else {
      raw.resize(nv);
      for (size_t i = 0; i < nv; ++i) raw[i] = static_cast<uint32_t>(i);
    }
    if (mode == kModeTriangles) {
      if (raw.size() % 3) rd.fail(what + ": " + std::to_string(raw.size()) + " indices are not whole triangles");
      md.indices = raw;
    } else {
      for (size_t i = 2; i < raw.size(); ++i) {
        if (mode == kModeTriangleStrip) {
          if (i % 2 == 0) md.indices.insert(md.indices.end(), {raw[i - 2], raw[i - 1], raw[i]});
          else md.indices.insert(md.indices.end(), {raw[i - 1], raw[i - 2], raw[i]});
        } else {
          md.indices.insert(md.indices.end(), {raw[0], raw[i - 1], raw[i]});
        }
      }
    }
    if (md.indices.empty()) return;
    if (L.determinant() < 0)  // a mirroring node transform flips the winding
      for (size_t t = 0; t + 2 < md.indices.size(); t += 3) std::swap(md.indices[t + 1], md.indices[t + 2]);
    if (const auto it = p.attributes.find("NORMAL"); it != p.attributes.end()) {
      const std::vector<float> n = rd.floats(it->second, 3, what + " NORMAL");
      if (n.size() != pos.size()) rd.fail(what + ": NORMAL and POSITION counts differ");
      for (size_t i = 0; i < nv; ++i) {
        Eigen::Vector3d v = N * Eigen::Vector3d(n[3 * i], n[3 * i + 1], n[3 * i + 2]);
        md.normals.push_back(v.norm() > 0 ? Eigen::Vector3f(v.normalized().cast<float>()) : Eigen::Vector3f::UnitZ());
      }
    } else {
      add_flat_normals(&md);
    }
    if (const auto it = p.attributes.find("COLOR_0"); it != p.attributes.end()) {
      const tinygltf::Accessor& a = rd.accessor(it->second, what + " COLOR_0");
      const int nc = a.type == TINYGLTF_TYPE_VEC4 ? 4 : 3;
      const std::vector<float> c = rd.floats(it->second, nc, what + " COLOR_0");
      if (c.size() / static_cast<size_t>(nc) != nv) rd.fail(what + ": COLOR_0 and POSITION counts differ");
      for (size_t i = 0; i < nv; ++i) md.colours.emplace_back(c[nc * i], c[nc * i + 1], c[nc * i + 2]);
    }
    // Material: base colour factor and texture.
    tinygltf::TextureInfo tex_info;
    if (p.material >= 0) {
      if (p.material >= static_cast<int>(m.materials.size()))
        rd.fail(what + " names material " + std::to_string(p.material) + ", which does not exist");
      const tinygltf::PbrMetallicRoughness& pbr = m.materials[static_cast<size_t>(p.material)].pbrMetallicRoughness;
      if (pbr.baseColorFactor.size() == 4)
        out.base_colour = Eigen::Vector4d(pbr.baseColorFactor[0], pbr.baseColorFactor[1], pbr.baseColorFactor[2],
                                          pbr.baseColorFactor[3]).cast<float>();
      tex_info = pbr.baseColorTexture;
    }
    if (tex_info.index >= 0) {
      if (tex_info.index >= static_cast<int>(m.textures.size()))
        rd.fail(what + " names texture " + std::to_string(tex_info.index) + ", which does not exist");
      const int source = m.textures[static_cast<size_t>(tex_info.index)].source;
      if (source < 0 || source >= static_cast<int>(m.images.size()))
        rd.fail("texture " + std::to_string(tex_info.index) + " names image " + std::to_string(source) +
                ", which does not exist");
      int tex_coord = tex_info.texCoord;
      if (auto e = tex_info.extensions.find("KHR_texture_transform");
          e != tex_info.extensions.end() && e->second.Has("texCoord"))
        tex_coord = e->second.Get("texCoord").GetNumberAsInt();
      const auto uv_it = p.attributes.find("TEXCOORD_" + std::to_string(tex_coord));
      if (uv_it != p.attributes.end()) {
        const std::vector<float> uv = rd.floats(uv_it->second, 2, what + " TEXCOORD");
        if (uv.size() / 2 != nv) rd.fail(what + ": TEXCOORD and POSITION counts differ");
        const Eigen::Matrix3f T = texture_transform(tex_info);
        for (size_t i = 0; i < nv; ++i) md.uvs.push_back((T * Eigen::Vector3f(uv[2 * i], uv[2 * i + 1], 1.0f)).head<2>());
        auto [slot, inserted] = texture_of_image.try_emplace(source, static_cast<int>(model.textures.size()));
        if (inserted) model.textures.push_back(image_to_bgr(m.images[static_cast<size_t>(source)], file, source));
        out.texture = slot->second;
      }
    }
    if (!md.valid()) rd.fail(what + ": inconsistent attribute sizes");
    for (const auto& v : md.positions) model.bounds.extend(v);
    model.primitives.push_back(std::move(out));
  };

  std::set<int> on_path;  // cycle guard
  size_t visits = 0;      // node instances: a DAG of shared children can multiply them
  std::function<void(int, const Eigen::Matrix4d&)> visit = [&](int ni, const Eigen::Matrix4d& parent) {
    if (ni < 0 || ni >= static_cast<int>(m.nodes.size()))
      rd.fail("node " + std::to_string(ni) + " does not exist (the file has " + std::to_string(m.nodes.size()) + ")");
    if (!on_path.insert(ni).second) rd.fail("node " + std::to_string(ni) + " is its own ancestor");
    if (on_path.size() > kMaxNodeDepth)
      rd.fail("the node hierarchy is deeper than " + std::to_string(kMaxNodeDepth) + " levels (the limit)");
    if (++visits > slam::io::kMaxModelPrimitives)
      rd.fail("more than " + std::to_string(slam::io::kMaxModelPrimitives) +
              " node instances in the default scene (the limit)");
    const tinygltf::Node& n = m.nodes[static_cast<size_t>(ni)];
    const Eigen::Matrix4d M = parent * node_matrix(n);
    if (n.mesh >= 0) {
      if (n.mesh >= static_cast<int>(m.meshes.size()))
        rd.fail("node " + std::to_string(ni) + " names mesh " + std::to_string(n.mesh) + ", which does not exist");
      const tinygltf::Mesh& mesh = m.meshes[static_cast<size_t>(n.mesh)];
      for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) add_primitive(mesh, pi, M);
    }
    for (int c : n.children) visit(c, M);
    on_path.erase(ni);
  };

  std::vector<int> roots;
  if (!m.scenes.empty()) {
    const int s = m.defaultScene >= 0 && m.defaultScene < static_cast<int>(m.scenes.size()) ? m.defaultScene : 0;
    roots = m.scenes[static_cast<size_t>(s)].nodes;
  } else {  // no scene: every node that is nobody's child
    std::vector<bool> is_child(m.nodes.size(), false);
    for (const auto& n : m.nodes)
      for (int c : n.children)
        if (c >= 0 && c < static_cast<int>(m.nodes.size())) is_child[static_cast<size_t>(c)] = true;
    for (size_t i = 0; i < m.nodes.size(); ++i)
      if (!is_child[i]) roots.push_back(static_cast<int>(i));
  }
  for (int r : roots) visit(r, Eigen::Matrix4d::Identity());
  if (model.primitives.empty()) throw RenderError(file + ": no triangles in the default scene");
  return model;
}

}  // namespace activemap::render
