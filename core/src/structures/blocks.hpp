// SPDX-License-Identifier: GPL-3.0-or-later
#pragma once
// Linear blocks and matrices as design files hold them (internal to the structures): transfer
// functions {"num": [...], "den": [...]} (highest power first), state-space systems {"A": [[...]],
// "B": ..., "C": ..., "D": ...} (matrices as arrays of rows; a plain list is a column for B, a row
// otherwise; a number is 1×1), read with messages naming the key, written back so they read equal,
// and checked (finite, proper, SISO, at most kMaxBlockOrder states).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "base/json_object_reader.hpp"
#include "resetlab/lti/linear_block.hpp"

namespace resetlab::detail {

/// How a plain list reads as a matrix.
enum class Flat { Row, Column };

Eigen::MatrixXd readMatrix(const ObjectReader& r, const json& v, const std::string& key, Flat flat);
/// A transfer function from the object `b` ({"num", "den"}; leading zeros dropped).
TransferFunction readTransferFunction(ObjectReader& b);
/// A block at `v`. `extra` names a key the caller reads from the same object into `extraMatrix`
/// (the reset block's A_rho).
LinearBlock readBlock(const json& v, const std::string& key, const std::string& source, const char* extra = nullptr,
                      std::optional<Eigen::MatrixXd>* extraMatrix = nullptr);

nlohmann::ordered_json matrixJson(const Eigen::MatrixXd& m);
nlohmann::ordered_json transferFunctionJson(const TransferFunction& g);
nlohmann::ordered_json blockJson(const LinearBlock& block);

inline constexpr int kMaxBlockOrder = 20;

/// Throws InputError "<key> must be …" unless the block is proper with finite entries, SISO with
/// consistent dimensions and at most kMaxBlockOrder states (at least one with `needsState`).
void checkBlock(const std::string& key, const LinearBlock& block, bool needsState);
/// Throws InputError unless `m` is rows × cols with finite entries.
void checkMatrix(const std::string& key, const Eigen::MatrixXd& m, Eigen::Index rows, Eigen::Index cols);

}  // namespace resetlab::detail
