/* assert_near: the float comparison every unit test uses. Include after
 * <cmocka.h> (it calls fail_msg). */
#ifndef ASSERT_NEAR_H
#define ASSERT_NEAR_H

#include <math.h>

/* Fail the test unless |got - want| <= tol; the message shows all three. */
static void assert_near(float got, float want, float tol)
{
    if (!(fabsf(got - want) <= tol))
        fail_msg("got %.6f, want %.6f +- %.6f", (double)got, (double)want, (double)tol);
}

#endif
