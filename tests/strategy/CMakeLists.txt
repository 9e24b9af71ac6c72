# tests of strategy: added as the library lands.
