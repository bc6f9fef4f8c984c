// Temporary entry point; replaced by the CLI11 front end.
int main() { return 0; }
