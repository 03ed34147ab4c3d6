/* The drive train the actuator tests share: motor 4.2e-6 kg m^2, 7e-4
 * N m s/rad, 0.6 N m/rad; gear 1 2e-6 kg m^2, N1 10, mesh 1e3 N m/rad and
 * 0.02 N m s/rad; gear 2 1e-5 kg m^2, N2 10; transmission 12e3 N m/rad
 * with half-gap delta (rad); load links 2e-4 kg m^2, 0.5 N m s/rad,
 * 1e3 N m/rad. */
#ifndef AEF_TRAIN_CASE_H
#define AEF_TRAIN_CASE_H

#include "aefin/actuator/drive_train.h"

aef_drive_train_t aef_test_train(double delta);

#endif /* AEF_TRAIN_CASE_H */
