// Depth pre-pass: depth only (the pipeline state masks colour); opaque materials have no alpha test.
void main() {}
