# uavcov.idl Count: a reason a sample was dropped, or a fault, and how often so far.
string what
uint64 total
