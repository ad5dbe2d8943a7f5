// footprint-links: none
// The empty application: newlib's crt0, semihosting exit and the vector table. Every other
// app's footprint is reported as its size minus this one's.
int main() { return 0; }
