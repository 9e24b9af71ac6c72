# tools library: targets are added as the library lands.
