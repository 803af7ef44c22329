#pragma once
// Determinism: a multithreaded BLAS (OpenBLAS) sums in an order that depends on its thread count,
// so CHOLMOD's supernodal factorisation would give results that differ in the last bits between
// machines. Every factorisation calls this first: it asks the loaded BLAS, whichever it is, for one
// thread (looked up at run time, so no BLAS is linked here).
namespace forcegrid {

void use_single_threaded_blas();

}  // namespace forcegrid
