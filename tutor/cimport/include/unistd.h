/* sleep, usleep ...: nothing a start-up frame needs */
#include <stddef.h>
