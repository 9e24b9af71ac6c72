# tests of engine: added as the library lands.
