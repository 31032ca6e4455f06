#pragma once
/// \file
/// \brief Phase 4's scalarised linear algebra: vectors and d x d tensors as lists of registers
/// (a tensor row-major, component a d + b = T[a][b]), and the register code of their operations.
/// Each function emits plain scalar instructions in a fixed order, so the same expression always
/// gives the same code, and CSE shares what two operations have in common (a determinant and an
/// adjugate share their minors).
#include <vector>

#include "code_builder.hpp"

namespace seiche::expr {

using Components = std::vector<Register>;

/// The product of `a` (rows x d, row-major) and `b` (d x columns): sum_k a[r][k] b[k][c], summed
/// in the order of k. A vector is a 1 x d row on the left, a d x 1 column on the right: so this is
/// u . v, T v, v^T T and A B.
Components matrix_product(CodeBuilder& code, int dimension, const Components& a, int rows,
                          const Components& b, int columns);
/// a b^T: [r][c] = a_r b_c.
Components outer_product(CodeBuilder& code, const Components& a, const Components& b);
/// T^T (no code: the registers reordered).
Components transposed(int dimension, const Components& m);
Register trace_of(CodeBuilder& code, int dimension, const Components& m);
/// The cofactors C[r][c] = (-1)^(r+c) minor(r, c); [1] in 1D.
Components cofactor_matrix(CodeBuilder& code, int dimension, const Components& m);
/// det by cofactor expansion along row 0 from `cofactors`; in 2D a00 a11 - a01 a10.
Register determinant_from(CodeBuilder& code, int dimension, const Components& m, const Components& cofactors);
Register determinant_of(CodeBuilder& code, int dimension, const Components& m);
/// adj(T) = C^T, so that T adj(T) = det(T) I.
Components adjugate_of(CodeBuilder& code, int dimension, const Components& m);
/// Each component divided by `divisor`.
Components divided(CodeBuilder& code, const Components& a, Register divisor);
/// T^-1 = adj(T) / det(T), each component divided by the determinant: a singular T gives
/// non-finite components (no test, no branch).
Components inverse_of(CodeBuilder& code, int dimension, const Components& m);

}  // namespace seiche::expr
