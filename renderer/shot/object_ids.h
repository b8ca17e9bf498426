// renderer/shot/object_ids.h — the object ids a shot gives its meshes (TriangleMesh::object_id, the
// id AOV): characters count from 0 in scene-file order, the ground and every prop have one fixed id
// each, far above any character count a scene can hold.
#pragma once

#include <cstddef>
#include <cstdint>

namespace md3r {

struct ObjectIds {
    static constexpr uint32_t kFirstCharacter = 0;
    static constexpr uint32_t kGround = 1000;
    static constexpr uint32_t kProps = 2000;  // all props share it (they differ in Cryptomatte)

    static constexpr uint32_t character(size_t index) { return kFirstCharacter + static_cast<uint32_t>(index); }
};

}  // namespace md3r
