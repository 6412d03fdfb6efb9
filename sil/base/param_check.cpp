// The one parameter check of the SIL bench: see sil/base/param_check.hpp.
#include "sil/base/param_check.hpp"

#include <stdexcept>

namespace sil {

void ParamCheck::operator()(bool ok, const std::string& what) const {
    if (!ok) {
        throw std::invalid_argument(std::string(owner_) + ": " + what);
    }
}

void ParamCheck::nonnegative(double v, const char* name) const {
    (*this)(finite_nonnegative(v), std::string(name) + " must be finite and >= 0 (got " + std::to_string(v) + ")");
}

void ParamCheck::positive(double v, const char* name) const {
    (*this)(finite_positive(v), std::string(name) + " must be finite and > 0 (got " + std::to_string(v) + ")");
}

void ParamCheck::probability(double v, const char* name) const {
    (*this)(std::isfinite(v) && v >= 0.0 && v <= 1.0,
            std::string(name) + " must be in [0, 1] (got " + std::to_string(v) + ")");
}

}  // namespace sil
