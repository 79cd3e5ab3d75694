/* nutate — private: asking the application's cancel hook (nt_output_set_cancel) from inside the
 * library, for work that polls it between steps (the compare set's workers). */
#ifndef NT_CORE_OUTPUT_CANCEL_H
#define NT_CORE_OUTPUT_CANCEL_H

#include <stdbool.h>

/* True when a hook is set and says stop; false with none. Any thread. */
bool nt_output_cancel_requested(void);

#endif
