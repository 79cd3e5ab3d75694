/* nutate — private: removing a directory tree (the compare report's staging, the fuzzers' run
 * directories). */
#ifndef NT_CORE_REMOVE_TREE_H
#define NT_CORE_REMOVE_TREE_H

/* Removes path and, when it is a directory, everything under it; a link is removed, never
 * followed. Best effort: what cannot be removed stays, and so does an entry whose path would
 * not fit 4 KiB (it is never cut short into another path). Any thread, one call per tree. */
void nt_remove_tree(const char *path);

#endif
