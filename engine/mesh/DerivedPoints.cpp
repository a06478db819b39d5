#include "mesh/DerivedPoints.hpp"

#include <algorithm>

namespace ptvk {

std::uint32_t DerivedPoints::add(std::span<const Weight> weights) {
    for (const auto& [id, w] : weights) {
        if (!is_tagged(id)) {
            weights_.emplace_back(id, w);
            continue;
        }
        const std::size_t k = id - kTag;
        for (std::size_t i = offsets_[k]; i < offsets_[k + 1]; ++i)
            weights_.emplace_back(weights_[i].first, weights_[i].second * w);
    }
    offsets_.push_back(weights_.size());
    return kTag + static_cast<std::uint32_t>(size() - 1);
}

std::uint32_t DerivedPoints::add_shared(const std::array<std::uint32_t, 4>& key, std::span<const Weight> weights) {
    if (auto it = shared_.find(key); it != shared_.end()) return it->second;
    const std::uint32_t id = add(weights);
    shared_.emplace(key, id);
    return id;
}

void DerivedPoints::finish(TetMesh& mesh) {
    file_count_ = mesh.positions.size();
    mesh.positions.reserve(file_count_ + size());
    for (std::size_t k = 0; k < size(); ++k) {
        glm::dvec3 p(0.0);
        for (std::size_t i = offsets_[k]; i < offsets_[k + 1]; ++i)
            p += weights_[i].second * mesh.positions[weights_[i].first];
        mesh.positions.push_back(p);
    }
    const auto base = static_cast<std::uint32_t>(file_count_);
    for (auto& t : mesh.tets)
        for (auto& v : t)
            if (is_tagged(v)) v = base + (v - kTag);
}

void DerivedPoints::extend(std::vector<double>& values) const {
    const std::size_t n = values.size();
    values.reserve(n + size());
    for (std::size_t k = 0; k < size(); ++k) {
        double s = 0.0;
        for (std::size_t i = offsets_[k]; i < offsets_[k + 1]; ++i)
            s += weights_[i].second * (weights_[i].first < n ? values[weights_[i].first] : 0.0);
        values.push_back(s);
    }
}

}  // namespace ptvk
