/*
** test_atmosphere.c: the ISA against its tabulated values (ICAO Doc 7488).
*/
#include "atmosphere.h"
#include "check.h"

int main(void)
{
    isa_state s;
    isa_at(0, 0, &s);
    CHECK_NEAR(s.density, 1.225, 1e-4, "sea level density 1.225 kg/m^3");
    CHECK_NEAR(s.pressure, 101325, 1e-6, "sea level pressure");
    isa_at(2000, 0, &s);
    CHECK_NEAR(s.density, 1.00649, 1e-4, "2000 m: density 1.0065");
    CHECK_NEAR(s.temperature, 275.15, 1e-9, "2000 m: 275.15 K");
    isa_at(11000, 0, &s);
    CHECK_NEAR(s.pressure, 22632, 2, "tropopause pressure 22632 Pa");
    isa_at(15000, 0, &s);
    CHECK_NEAR(s.pressure, 12045, 3, "15 km: 12045 Pa (isothermal layer)");
    isa_at(1000, 20, &s);
    isa_state std;
    isa_at(1000, 0, &std);
    CHECK_NEAR(s.pressure, std.pressure, 1e-9, "ISA+20: same pressure");
    CHECK(s.density < std.density * 0.94, "ISA+20: thinner air");
    CHECK_NEAR(isa_pressure_altitude(std.pressure), 1000, 1e-6, "pressure altitude inverts the column");
    CHECK_NEAR(isa_pressure_altitude(12045), 15000, 2, "and above the tropopause");
    return CHECK_DONE();
}
