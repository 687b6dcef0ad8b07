// summary.json and other JSON documents (nlohmann::json), written atomically.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <nlohmann/json.hpp>

namespace flexwave {

void write_json(const std::filesystem::path& path, const nlohmann::json& doc);
// Reads a JSON file if it exists (an empty object otherwise): runs add their part to summary.json.
nlohmann::json read_json_or_empty(const std::filesystem::path& path);
// A vector as a JSON array of numbers.
nlohmann::json json_array(const Eigen::VectorXd& v);

}  // namespace flexwave
