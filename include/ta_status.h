/*
 * ta_status.h - status codes shared by every layer.  Library code never prints
 * and never exits: it returns one of these and, where it can, fills a message.
 * The values double as the command line's exit codes where they overlap.
 */
#ifndef TA_STATUS_H
#define TA_STATUS_H

typedef enum {
    TA_OK = 0,
    TA_ERR_INPUT = 2,   /* bad file, bad argument, physically impossible value */
    TA_ERR_NUMERIC = 3, /* the solver or optimiser failed; the message says why */
    TA_ERR_NOMEM = 4,   /* allocation failed */
    TA_ERR_IO = 5       /* a file could not be read or written */
} ta_status;

#endif
