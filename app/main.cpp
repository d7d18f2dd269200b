// Placeholder until the command line lands (issue: foundation).
int main() { return 0; }
