#pragma once
// A process-wide request to stop the computation now (Ctrl-C in the Python module, a host
// program's own signal handler). Every minimiser checks it at each iteration and then stops with
// Termination::Cancelled and the message "interrupted"; the scenarios stop after a cancelled
// minimisation, so a run ends within one iteration and reports itself as not converged.
//
// request_interrupt() is async-signal-safe (a lock-free atomic store): it may be called from a
// signal handler. The request stays until clear_interrupt().

namespace erythro {

void request_interrupt() noexcept;
void clear_interrupt() noexcept;
bool interrupt_requested() noexcept;

}  // namespace erythro
