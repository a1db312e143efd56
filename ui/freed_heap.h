// Heap that a closed window freed, handed back to the system (docs/reliability.md, "Soak").
#pragma once

namespace ui {
// glibc keeps freed heap pages resident for reuse; a new window's GL contexts and VTK pipelines
// then land on those dirty pages and keep them resident, while in the first window the same
// large buffers were fresh mappings of which only the touched pages counted. Called once a
// MainWindow and everything it made are gone: free pages go back (malloc_trim), and the next
// window starts on clean ones. A no-op where the C library is not glibc.
void returnFreedHeap();
}  // namespace ui
