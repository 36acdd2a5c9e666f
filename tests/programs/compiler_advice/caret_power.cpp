// a^2 for a power.
// expect advice: ^ is not a power in C++
double square(double a) { return a ^ 2; }
