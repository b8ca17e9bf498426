// loaders/gltf/gltf_reader.cpp — read_gltf / parse_gltf: file checks, tinygltf load from memory, Model → GltfScene.
// One of the two files that include <tiny_gltf.h> (the library is Debian's compiled .so).
#include "loaders/gltf/gltf_reader.h"

#include <cstring>
#include <exception>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include <tiny_gltf.h>

#include "loaders/gltf/gltf_accessor.h"
#include "loaders/gltf/gltf_finite.h"
#include "loaders/gltf/gltf_prescan.h"
#include "loaders/gltf/gltf_sandbox_fs.h"
#include "loaders/gltf/gltf_transform.h"

namespace md3r {

namespace fs = std::filesystem;

namespace {

// The bytes every image may keep in total. Images that name a buffer view each get their own
// copy of it, so without this a 1.4 MB file of 400 images of one 1 MB view held 830 MB.
struct ImageBudget {
    uint64_t limit = 0;
    uint64_t remaining = 0;
    std::string over;  // the first image refused, and why
};

// Keeps the encoded bytes in Image::image (never decodes; OIIO does that in the renderer).
bool keep_encoded_image(tinygltf::Image* image, const int index, std::string* err, std::string*, int, int,
                        const unsigned char* bytes, int size, void* user) {
    auto& budget = *static_cast<ImageBudget*>(user);
    if (size > 0 && static_cast<uint64_t>(size) > budget.remaining) {
        if (budget.over.empty())
            budget.over = "image " + std::to_string(index) + " (" + std::to_string(size) +
                          " bytes) takes the file's images past the limit of " + std::to_string(budget.limit) +
                          " bytes (" + std::to_string(budget.remaining) + " left)";
        if (err) *err += budget.over;
        return false;
    }
    if (size > 0 && bytes) {
        image->image.assign(bytes, bytes + size);
        budget.remaining -= static_cast<uint64_t>(size);
    }
    image->width = image->height = image->component = -1;
    return true;
}

std::string sniff_mime(const std::vector<unsigned char>& b) {
    static const unsigned char png[8] = {0x89, 'P', 'N', 'G', 0x0D, 0x0A, 0x1A, 0x0A};
    if (b.size() >= 8 && std::memcmp(b.data(), png, 8) == 0) return "image/png";
    if (b.size() >= 3 && b[0] == 0xFF && b[1] == 0xD8 && b[2] == 0xFF) return "image/jpeg";
    return {};
}

void add_warnings(Diagnostics& diag, const SourceLoc& loc, const std::string& text) {
    std::istringstream lines(text);
    std::string line;
    while (std::getline(lines, line))
        if (!line.empty()) diag.warn(loc, "tinygltf: " + line);
}

std::string first_line(const std::string& s) {
    std::string out = s.substr(0, s.find('\n'));
    return out.empty() ? "unknown error" : out;
}

uint32_t le32(const unsigned char* p) { return uint32_t(p[0]) | uint32_t(p[1]) << 8 | uint32_t(p[2]) << 16 | uint32_t(p[3]) << 24; }

// The GLB container: header and chunk framing (tinygltf checks this too; we want located errors).
Expected<std::string_view> glb_json_chunk(std::span<const unsigned char> bytes, const std::string& label) {
    if (bytes.size() < 20)
        return fail(SourceLoc::at_offset(label, 0), "truncated GLB: " + std::to_string(bytes.size()) +
                                                        " bytes, a GLB header needs 20");
    const uint32_t version = le32(&bytes[4]), length = le32(&bytes[8]);
    const uint32_t json_len = le32(&bytes[12]), json_type = le32(&bytes[16]);
    if (version != 2) return fail(SourceLoc::at_offset(label, 4), "GLB version " + std::to_string(version) + ", expected 2");
    if (length > bytes.size())
        return fail(SourceLoc::at_offset(label, 8), "truncated GLB: header says " + std::to_string(length) +
                                                        " bytes, the file has " + std::to_string(bytes.size()));
    if (json_type != 0x4E4F534Au) return fail(SourceLoc::at_offset(label, 16), "GLB first chunk is not JSON");
    if (uint64_t(json_len) + 20 > length || json_len == 0)
        return fail(SourceLoc::at_offset(label, 12), "truncated GLB: JSON chunk of " + std::to_string(json_len) +
                                                         " bytes does not fit in " + std::to_string(length));
    uint64_t bin_at = 20ull + json_len;
    if (bin_at < length) {
        if (bin_at + 8 > length)
            return fail(SourceLoc::at_offset(label, int64_t(bin_at)), "truncated GLB: incomplete BIN chunk header");
        const uint32_t bin_len = le32(&bytes[size_t(bin_at)]);
        if (bin_at + 8 + bin_len > length)
            return fail(SourceLoc::at_offset(label, int64_t(bin_at)),
                        "truncated GLB: BIN chunk of " + std::to_string(bin_len) + " bytes exceeds the file length " +
                            std::to_string(length));
    }
    return std::string_view(reinterpret_cast<const char*>(bytes.data()) + 20, json_len);
}

struct Converter {
    tinygltf::Model& m;  // images are moved out of it one by one
    const GltfLimits& limits;
    Diagnostics& diag;
    SourceLoc loc;
    GltfScene out;
    std::vector<int> image_map;  // model image → out.images index or -1
    uint64_t vertices = 0, triangles = 0;

    void convert_images() {
        image_map.assign(m.images.size(), -1);
        for (size_t i = 0; i < m.images.size(); ++i) {
            tinygltf::Image& im = m.images[i];
            if (im.image.empty()) {
                diag.warn(loc, "image " + std::to_string(i) + " ('" + (im.uri.empty() ? im.name : im.uri) +
                                   "') could not be loaded; materials using it are untextured");
                continue;
            }
            GltfImage g;
            g.name = im.name.empty() ? im.uri : im.name;
            g.mime_type = sniff_mime(im.image);
            if (g.mime_type.empty()) g.mime_type = im.mimeType;
            g.encoded.resize(im.image.size());
            std::memcpy(g.encoded.data(), im.image.data(), im.image.size());
            std::vector<unsigned char>().swap(im.image);  // so the images are not all held twice
            image_map[i] = int(out.images.size());
            out.images.push_back(std::move(g));
        }
    }

    void convert_materials() {
        for (size_t i = 0; i < m.materials.size(); ++i) {
            const tinygltf::Material& src = m.materials[i];
            const std::string who = "material " + std::to_string(i) + " ('" + src.name + "')";
            GltfMaterial g;
            g.name = src.name;
            const auto& pbr = src.pbrMetallicRoughness;
            if (pbr.baseColorFactor.size() == 4)
                g.base_color_factor = {float(pbr.baseColorFactor[0]), float(pbr.baseColorFactor[1]),
                                       float(pbr.baseColorFactor[2]), float(pbr.baseColorFactor[3])};
            if (pbr.baseColorTexture.index >= 0) {
                const int t = pbr.baseColorTexture.index;
                const int s = size_t(t) < m.textures.size() ? m.textures[size_t(t)].source : -1;
                if (s >= 0 && size_t(s) < image_map.size())
                    g.base_color_image = image_map[size_t(s)];
                else
                    diag.warn(loc, who + ": base colour texture " + std::to_string(t) + " has no valid image");
                if (pbr.baseColorTexture.texCoord != 0)
                    diag.warn(loc, who + ": base colour texture uses TEXCOORD_" +
                                       std::to_string(pbr.baseColorTexture.texCoord) + "; TEXCOORD_0 is used instead");
            }
            g.metallic = float(pbr.metallicFactor);
            g.roughness = float(pbr.roughnessFactor);
            if (src.alphaMode == "MASK") g.alpha_mode = GltfMaterial::AlphaMode::Mask;
            else if (src.alphaMode == "BLEND") g.alpha_mode = GltfMaterial::AlphaMode::Blend;
            else if (src.alphaMode != "OPAQUE") diag.warn(loc, who + ": unknown alphaMode '" + src.alphaMode + "', using OPAQUE");
            g.alpha_cutoff = float(src.alphaCutoff);
            g.double_sided = src.doubleSided;
            if (src.emissiveFactor.size() == 3)
                g.emissive_factor = {float(src.emissiveFactor[0]), float(src.emissiveFactor[1]), float(src.emissiveFactor[2])};
            out.materials.push_back(std::move(g));
        }
    }

    // Why an accessor cannot be read by this importer (skip with a warning), or "" if it can.
    std::string unsupported(int index) const {
        if (index < 0 || size_t(index) >= m.accessors.size()) return "accessor " + std::to_string(index) + " does not exist";
        const tinygltf::Accessor& a = m.accessors[size_t(index)];
        if (a.sparse.isSparse) return "accessor " + std::to_string(index) + " is sparse (not supported)";
        if (a.bufferView < 0) return "accessor " + std::to_string(index) + " has no bufferView (not supported)";
        return {};
    }

    Expected<AccessorView> view(int index, const std::string& role) const {
        const tinygltf::Accessor& a = m.accessors[size_t(index)];
        AccessorView v;
        v.what = "accessor " + std::to_string(index) + " (" + role + ")";
        if (size_t(a.bufferView) >= m.bufferViews.size()) return fail(loc, v.what + ": bufferView does not exist");
        const tinygltf::BufferView& bv = m.bufferViews[size_t(a.bufferView)];
        if (bv.buffer < 0 || size_t(bv.buffer) >= m.buffers.size()) return fail(loc, v.what + ": buffer does not exist");
        const tinygltf::Buffer& b = m.buffers[size_t(bv.buffer)];
        v.buffer = b.data.data();
        v.buffer_size = b.data.size();
        v.view_offset = bv.byteOffset;
        v.view_length = bv.byteLength;
        v.view_stride = bv.byteStride;
        v.accessor_offset = a.byteOffset;
        v.count = a.count;
        v.component_type = a.componentType;
        v.components = a.type == TINYGLTF_TYPE_SCALAR ? 1
                       : (a.type >= 2 && a.type <= 4) ? a.type
                                                      : 0;
        v.normalized = a.normalized;
        if (auto r = validate_accessor(v, loc); !r) return fail(r.error());
        return v;
    }

    // Appends the primitives of `mesh_index`, baked with `world`.
    Expected<void> emit_mesh(int mesh_index, const glm::dmat4& world) {
        const tinygltf::Mesh& mesh = m.meshes[size_t(mesh_index)];
        const std::string mesh_name = mesh.name.empty() ? "mesh " + std::to_string(mesh_index) : mesh.name;
        for (size_t pi = 0; pi < mesh.primitives.size(); ++pi) {
            const tinygltf::Primitive& p = mesh.primitives[pi];
            const std::string who = mesh.primitives.size() > 1 ? mesh_name + "/" + std::to_string(pi) : mesh_name;
            if (p.mode != TINYGLTF_MODE_TRIANGLES && p.mode != -1) {
                diag.warn(loc, "'" + who + "': primitive mode " + std::to_string(p.mode) + " is not triangles; skipped");
                continue;
            }
            auto pos_it = p.attributes.find("POSITION");
            if (pos_it == p.attributes.end()) {
                diag.warn(loc, "'" + who + "': no POSITION attribute; skipped");
                continue;
            }
            if (std::string why = unsupported(pos_it->second); !why.empty()) {
                diag.warn(loc, "'" + who + "': " + why + "; skipped");
                continue;
            }
            if (!p.targets.empty()) diag.warn(loc, "'" + who + "': morph targets ignored");
            MD3R_TRY(AccessorView pos_view, view(pos_it->second, "POSITION"));
            if (pos_view.component_type != kGltfFloat || pos_view.components != 3) {
                diag.warn(loc, "'" + who + "': POSITION is not VEC3 FLOAT (quantized meshes are not supported); skipped");
                continue;
            }
            if (pos_view.count > limits.max_vertices - vertices)
                return fail(loc, "more than " + std::to_string(limits.max_vertices) + " vertices (limit)");
            GltfPrimitive g;
            g.name = who;
            MD3R_TRY(g.positions, read_vec3_float(pos_view, loc));
            const size_t nv = g.positions.size();

            if (auto it = p.attributes.find("NORMAL"); it != p.attributes.end()) {
                if (std::string why = unsupported(it->second); !why.empty()) {
                    diag.warn(loc, "'" + who + "': NORMAL " + why + "; normals dropped");
                } else {
                    MD3R_TRY(AccessorView nv_view, view(it->second, "NORMAL"));
                    MD3R_TRY(g.normals, read_vec3_float(nv_view, loc));
                    if (g.normals.size() != nv) {
                        diag.warn(loc, "'" + who + "': NORMAL count differs from POSITION; normals dropped");
                        g.normals.clear();
                    }
                }
            }
            if (auto it = p.attributes.find("TEXCOORD_0"); it != p.attributes.end()) {
                if (std::string why = unsupported(it->second); !why.empty()) {
                    diag.warn(loc, "'" + who + "': TEXCOORD_0 " + why + "; uvs dropped");
                } else {
                    MD3R_TRY(AccessorView uv_view, view(it->second, "TEXCOORD_0"));
                    MD3R_TRY(g.uvs, read_texcoords(uv_view, loc));
                    if (g.uvs.size() != nv) {
                        diag.warn(loc, "'" + who + "': TEXCOORD_0 count differs from POSITION; uvs dropped");
                        g.uvs.clear();
                    }
                }
            }

            if (p.indices >= 0) {
                if (std::string why = unsupported(p.indices); !why.empty()) {
                    diag.warn(loc, "'" + who + "': indices " + why + "; skipped");
                    continue;
                }
                MD3R_TRY(AccessorView ix_view, view(p.indices, "indices"));
                if (ix_view.count / 3 > limits.max_triangles - triangles)
                    return fail(loc, "more than " + std::to_string(limits.max_triangles) + " triangles (limit)");
                MD3R_TRY(g.indices, read_indices(ix_view, loc));
                for (uint32_t ix : g.indices)
                    if (ix >= nv)
                        return fail(loc, ix_view.what + ": index " + std::to_string(ix) + " >= " +
                                             std::to_string(nv) + " vertices");
            } else {
                if (nv / 3 > limits.max_triangles - triangles)
                    return fail(loc, "more than " + std::to_string(limits.max_triangles) + " triangles (limit)");
                g.indices.resize(nv);
                for (size_t i = 0; i < nv; ++i) g.indices[i] = uint32_t(i);
            }
            if (g.indices.size() % 3 != 0) {
                diag.warn(loc, "'" + who + "': index count " + std::to_string(g.indices.size()) +
                                   " is not a multiple of 3; the extra indices are dropped");
                g.indices.resize(g.indices.size() / 3 * 3);
            }
            if (g.indices.empty()) {
                diag.warn(loc, "'" + who + "': no triangles; skipped");
                continue;
            }
            if (p.material >= 0 && size_t(p.material) < out.materials.size()) {
                g.material = p.material;
            } else if (p.material >= 0) {
                diag.warn(loc, "'" + who + "': material " + std::to_string(p.material) + " does not exist");
            }
            if (auto fin = refuse_nonfinite_positions(g, who, loc, ""); !fin) return fail(fin.error());
            sanitize_normals_and_uvs(g, who, loc, diag);
            bake_transform(g, world);
            if (auto fin = refuse_nonfinite_positions(g, who, loc, " after its node transform"); !fin)
                return fail(fin.error());
            vertices += nv;
            triangles += g.indices.size() / 3;
            out.primitives.push_back(std::move(g));
        }
        return {};
    }

    Expected<void> walk_nodes() {
        std::vector<int> roots;
        if (!m.scenes.empty()) {
            int s = m.defaultScene >= 0 && size_t(m.defaultScene) < m.scenes.size() ? m.defaultScene : 0;
            roots = m.scenes[size_t(s)].nodes;
        } else {  // no scene: every node that is nobody's child
            std::vector<bool> is_child(m.nodes.size(), false);
            for (const auto& n : m.nodes)
                for (int c : n.children)
                    if (c >= 0 && size_t(c) < m.nodes.size()) is_child[size_t(c)] = true;
            for (size_t i = 0; i < m.nodes.size(); ++i)
                if (!is_child[i]) roots.push_back(int(i));
        }
        std::vector<bool> visited(m.nodes.size(), false);
        std::vector<std::pair<int, glm::dmat4>> stack;
        for (auto it = roots.rbegin(); it != roots.rend(); ++it) stack.emplace_back(*it, glm::dmat4(1.0));
        while (!stack.empty()) {
            auto [index, parent] = stack.back();
            stack.pop_back();
            if (index < 0 || size_t(index) >= m.nodes.size()) {
                diag.warn(loc, "node " + std::to_string(index) + " does not exist; ignored");
                continue;
            }
            if (visited[size_t(index)]) {
                diag.warn(loc, "node " + std::to_string(index) + " is reached twice (cycle or shared child); ignored");
                continue;
            }
            visited[size_t(index)] = true;
            const tinygltf::Node& n = m.nodes[size_t(index)];
            const glm::dmat4 world = parent * gltf_node_local_matrix(n.matrix, n.translation, n.rotation, n.scale);
            if (n.mesh >= 0) {
                if (size_t(n.mesh) < m.meshes.size()) {
                    if (auto r = emit_mesh(n.mesh, world); !r) return r;
                } else {
                    diag.warn(loc, "node " + std::to_string(index) + ": mesh " + std::to_string(n.mesh) + " does not exist");
                }
            }
            for (auto c = n.children.rbegin(); c != n.children.rend(); ++c) stack.emplace_back(*c, world);
        }
        return {};
    }
};

Expected<GltfScene> parse_gltf_impl(std::span<const unsigned char> bytes, const fs::path& folder,
                                    const std::string& label, const GltfLimits& limits, Diagnostics& diag) {
    const SourceLoc loc{label};
    if (bytes.size() > limits.max_file_bytes)
        return fail(loc, "file is " + std::to_string(bytes.size()) + " bytes, over the limit of " +
                             std::to_string(limits.max_file_bytes) + " bytes");
    const bool glb = bytes.size() >= 4 && std::memcmp(bytes.data(), "glTF", 4) == 0;
    std::string_view json;
    if (glb) {
        MD3R_TRY(json, glb_json_chunk(bytes, label));
    } else {
        json = std::string_view(reinterpret_cast<const char*>(bytes.data()), bytes.size());
    }
    std::string_view scan = json;
    int64_t scan_offset = glb ? 20 : 0;
    if (scan.substr(0, 3) == "\xEF\xBB\xBF") {  // UTF-8 byte order mark
        scan.remove_prefix(3);
        scan_offset += 3;
    }
    if (auto r = prescan_gltf_json(scan, scan_offset, folder, label); !r) return fail(r.error());

    SandboxFs box{folder, limits.max_file_bytes - bytes.size(), {}, {}};
    tinygltf::FsCallbacks callbacks{};
    callbacks.FileExists = &sandbox_file_exists;
    callbacks.ExpandFilePath = &sandbox_expand_path;
    callbacks.ReadWholeFile = &sandbox_read_whole_file;
    callbacks.WriteWholeFile = &sandbox_write_whole_file;
    callbacks.user_data = &box;

    tinygltf::TinyGLTF loader;
    loader.SetFsCallbacks(callbacks);
    ImageBudget images{limits.max_image_bytes, limits.max_image_bytes, {}};
    loader.SetImageLoader(&keep_encoded_image, &images);
    tinygltf::Model model;
    std::string err, warn;
    const std::string base_dir = folder.string();
    bool ok = glb ? loader.LoadBinaryFromMemory(&model, &err, &warn, bytes.data(), unsigned(bytes.size()), base_dir)
                  : loader.LoadASCIIFromString(&model, &err, &warn, json.data(), unsigned(json.size()), base_dir);
    add_warnings(diag, loc, warn);
    if (!box.over_budget.empty()) return fail(loc, box.over_budget);
    if (!images.over.empty()) return fail(loc, images.over);
    if (!ok && !box.refused_outside.empty()) return fail(loc, "refused " + box.refused_outside);
    if (!ok) return fail(loc, "tinygltf: " + first_line(err));
    if (!box.refused_outside.empty()) diag.warn(loc, "refused to open " + box.refused_outside);

    Converter c{model, limits, diag, loc, {}, {}, 0, 0};
    c.convert_images();
    c.convert_materials();
    if (auto r = c.walk_nodes(); !r) return fail(r.error());
    return std::move(c.out);
}

Expected<GltfScene> read_gltf_impl(const fs::path& file, const GltfLimits& limits, Diagnostics& diag) {
    const std::string label = file.filename().string();
    const SourceLoc loc{label};
    std::error_code ec;
    if (!fs::is_regular_file(file, ec)) return fail(loc, "not a readable file: " + file.string());
    const uint64_t size = fs::file_size(file, ec);
    if (ec) return fail(loc, "cannot read the file size");
    if (size > limits.max_file_bytes)
        return fail(loc, "file is " + std::to_string(size) + " bytes, over the limit of " +
                             std::to_string(limits.max_file_bytes) + " bytes");
    std::vector<unsigned char> bytes(static_cast<size_t>(size));
    {
        std::ifstream in(file, std::ios::binary);
        if (!in) return fail(loc, "cannot open the file");
        in.read(reinterpret_cast<char*>(bytes.data()), std::streamsize(size));
        if (uint64_t(in.gcount()) != size) return fail(loc, "short read");
    }
    const fs::path folder = fs::weakly_canonical(fs::absolute(file, ec).parent_path(), ec);
    if (ec) return fail(loc, "cannot resolve the scene folder");
    return parse_gltf_impl(bytes, folder, label, limits, diag);
}

// tinygltf / allocation failures must not cross the module boundary.
template <class F>
Expected<GltfScene> no_throw(const std::string& label, F&& f) {
    try {
        return f();
    } catch (const std::exception& e) {
        return fail(SourceLoc{label}, std::string("glTF load failed: ") + e.what());
    } catch (...) {
        return fail(SourceLoc{label}, "glTF load failed: unknown exception");
    }
}

}  // namespace

Expected<GltfScene> read_gltf(const fs::path& file, const GltfLimits& limits, Diagnostics& diag) {
    return no_throw(file.filename().string(), [&] { return read_gltf_impl(file, limits, diag); });
}

Expected<GltfScene> parse_gltf(std::span<const unsigned char> bytes, const fs::path& folder, const std::string& label,
                               const GltfLimits& limits, Diagnostics& diag) {
    return no_throw(label, [&] { return parse_gltf_impl(bytes, folder, label, limits, diag); });
}

}  // namespace md3r
