<?xml version='1.0' encoding='UTF-8'?>
<routes>
  <vType id="t1" length="4.35" width="1.75" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t2" length="4.83" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t3" length="5.02" width="1.86" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t4" length="5.13" width="2.03" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t5" length="4.94" width="1.91" maxSpeed="15.86" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t6" length="4.82" width="1.96" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t7" length="4.82" width="1.90" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t8" length="4.39" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t9" length="4.71" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t10" length="4.53" width="1.76" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t11" length="4.96" width="1.93" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t12" length="3.98" width="1.63" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t13" length="4.62" width="1.89" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t14" length="5.36" width="1.98" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t15" length="4.54" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t16" length="4.56" width="1.79" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t17" length="4.55" width="1.87" maxSpeed="15.40" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t18" length="4.41" width="1.74" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t19" length="5.29" width="1.97" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t20" length="4.76" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t21" length="4.13" width="1.68" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t22" length="4.71" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t23" length="4.54" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t24" length="4.42" width="1.66" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t25" length="3.98" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t26" length="4.76" width="1.85" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t27" length="4.93" width="1.94" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t28" length="4.39" width="1.73" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t29" length="5.02" width="1.93" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t30" length="4.44" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t31" length="4.41" width="1.78" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t32" length="3.93" width="1.66" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t33" length="4.73" width="1.95" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t34" length="4.22" width="1.67" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t35" length="4.38" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t36" length="4.06" width="1.71" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t37" length="4.59" width="1.84" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t38" length="4.12" width="1.64" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t39" length="4.27" width="1.78" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t40" length="4.62" width="1.78" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t41" length="4.76" width="1.82" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t42" length="4.02" width="1.60" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t43" length="4.78" width="1.86" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t44" length="4.64" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t45" length="4.12" width="1.60" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t46" length="4.95" width="1.90" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t47" length="4.15" width="1.70" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t48" length="4.44" width="1.74" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t49" length="4.54" width="1.78" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t50" length="4.92" width="1.93" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t51" length="5.10" width="1.95" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t52" length="4.55" width="1.91" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t53" length="5.19" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t54" length="4.60" width="1.82" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t55" length="4.61" width="1.80" maxSpeed="15.15" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t56" length="4.48" width="1.82" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t57" length="4.41" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t58" length="4.87" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t59" length="3.95" width="1.67" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t60" length="4.43" width="1.77" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t61" length="4.60" width="1.90" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t62" length="4.56" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t63" length="4.50" width="1.73" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t64" length="4.17" width="1.77" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t65" length="4.42" width="1.70" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t66" length="4.39" width="1.75" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t67" length="3.93" width="1.68" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t68" length="4.16" width="1.68" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t69" length="4.16" width="1.73" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t70" length="4.64" width="1.82" maxSpeed="15.36" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t71" length="4.27" width="1.71" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t72" length="4.95" width="2.00" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t73" length="4.59" width="1.77" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t74" length="4.41" width="1.67" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t75" length="4.30" width="1.71" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t76" length="4.92" width="1.93" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t77" length="4.51" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t78" length="4.54" width="1.82" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t79" length="4.33" width="1.85" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t80" length="4.50" width="1.75" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t81" length="4.55" width="1.82" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t82" length="4.34" width="1.78" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t83" length="4.82" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t84" length="4.19" width="1.80" maxSpeed="15.14" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t85" length="4.67" width="1.77" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t86" length="5.29" width="2.00" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t87" length="5.13" width="1.96" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t88" length="4.32" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t89" length="4.90" width="1.84" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t90" length="4.56" width="1.85" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t91" length="4.89" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t92" length="4.92" width="1.89" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t93" length="5.17" width="1.99" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t94" length="4.84" width="1.93" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t95" length="4.57" width="1.75" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t96" length="4.39" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t97" length="4.67" width="1.79" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t98" length="4.52" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t99" length="3.81" width="1.66" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t100" length="4.55" width="1.90" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t101" length="4.38" width="1.74" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t102" length="4.82" width="1.88" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t103" length="4.56" width="1.90" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t104" length="4.61" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t105" length="4.67" width="1.89" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t106" length="4.21" width="1.70" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t107" length="4.70" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t108" length="4.69" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t109" length="4.80" width="1.93" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t110" length="4.52" width="1.74" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t111" length="5.50" width="2.04" maxSpeed="16.10" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t112" length="4.46" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t113" length="4.11" width="1.70" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t114" length="4.60" width="1.89" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t115" length="3.83" width="1.60" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t116" length="4.61" width="1.92" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t117" length="4.59" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t118" length="4.89" width="1.86" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t119" length="4.35" width="1.76" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t120" length="4.63" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t121" length="4.30" width="1.76" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t122" length="4.19" width="1.79" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t123" length="4.52" width="1.78" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t124" length="4.52" width="1.86" maxSpeed="15.88" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t125" length="4.91" width="1.92" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t126" length="4.98" width="1.95" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t127" length="4.29" width="1.78" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t128" length="4.81" width="1.89" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t129" length="4.85" width="1.93" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t130" length="4.36" width="1.75" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t131" length="5.00" width="1.88" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t132" length="4.98" width="1.97" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t133" length="4.64" width="1.85" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t134" length="4.26" width="1.84" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t135" length="4.19" width="1.86" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t136" length="4.63" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t137" length="5.16" width="1.92" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t138" length="4.30" width="1.68" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t139" length="5.09" width="1.96" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t140" length="4.74" width="1.82" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t141" length="5.14" width="1.91" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t142" length="3.87" width="1.70" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t143" length="4.79" width="1.89" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t144" length="4.15" width="1.64" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t145" length="5.09" width="1.93" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vehicle id="1" type="t1" depart="0.7" departLane="0" departPos="4.15" departSpeed="9.86" arrivalPos="84.01" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="2" type="t2" depart="2.6" departLane="0" departPos="4.63" departSpeed="11.38" arrivalPos="83.37" insertionChecks="none" speedFactor="1.069">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="3" type="t3" depart="2.8" departLane="0" departPos="4.82" departSpeed="11.59" arrivalPos="82.98" insertionChecks="none" speedFactor="1.089">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="4" type="t4" depart="3.9" departLane="0" departPos="4.93" departSpeed="11.74" arrivalPos="83.98" insertionChecks="none" speedFactor="1.103">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="5" type="t5" depart="4.6" departLane="0" departPos="4.74" departSpeed="9.33" arrivalPos="83.19" insertionChecks="none" speedFactor="1.241">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="6" type="t6" depart="5.3" departLane="0" departPos="4.62" departSpeed="10.69" arrivalPos="83.98" insertionChecks="none" speedFactor="1.004">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="7" type="t7" depart="6.9" departLane="0" departPos="4.62" departSpeed="8.44" arrivalPos="83.41" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="8" type="t8" depart="8.0" departLane="0" departPos="4.19" departSpeed="11.66" arrivalPos="84.02" insertionChecks="none" speedFactor="1.095">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="9" type="t9" depart="9.5" departLane="0" departPos="4.51" departSpeed="9.87" arrivalPos="83.28" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="10" type="t10" depart="9.9" departLane="0" departPos="4.33" departSpeed="11.34" arrivalPos="84.13" insertionChecks="none" speedFactor="1.065">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="11" type="t11" depart="13.6" departLane="0" departPos="4.76" departSpeed="11.74" arrivalPos="83.76" insertionChecks="none" speedFactor="1.103">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="12" type="t12" depart="16.6" departLane="0" departPos="3.78" departSpeed="9.25" arrivalPos="84.19" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="13" type="t13" depart="19.5" departLane="0" departPos="4.42" departSpeed="12.12" arrivalPos="84.21" insertionChecks="none" speedFactor="1.138">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="14" type="t14" depart="22.0" departLane="0" departPos="5.16" departSpeed="10.79" arrivalPos="82.93" insertionChecks="none" speedFactor="1.013">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="15" type="t15" depart="23.2" departLane="0" departPos="4.34" departSpeed="11.20" arrivalPos="83.58" insertionChecks="none" speedFactor="1.052">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="16" type="t16" depart="24.9" departLane="0" departPos="4.36" departSpeed="10.62" arrivalPos="83.86" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="17" type="t17" depart="25.3" departLane="0" departPos="4.35" departSpeed="12.28" arrivalPos="83.68" insertionChecks="none" speedFactor="1.205">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="18" type="t18" depart="25.8" departLane="0" departPos="4.21" departSpeed="11.62" arrivalPos="84.07" insertionChecks="none" speedFactor="1.091">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="19" type="t19" depart="27.7" departLane="0" departPos="5.09" departSpeed="12.32" arrivalPos="82.98" insertionChecks="none" speedFactor="1.157">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="20" type="t20" depart="28.1" departLane="0" departPos="4.56" departSpeed="10.23" arrivalPos="83.22" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="21" type="t21" depart="29.3" departLane="0" departPos="3.93" departSpeed="10.39" arrivalPos="84.48" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="22" type="t22" depart="29.4" departLane="0" departPos="4.51" departSpeed="10.60" arrivalPos="83.78" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="23" type="t23" depart="30.9" departLane="0" departPos="4.34" departSpeed="12.09" arrivalPos="83.53" insertionChecks="none" speedFactor="1.135">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="24" type="t24" depart="33.0" departLane="0" departPos="4.22" departSpeed="10.16" arrivalPos="84.26" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="25" type="t25" depart="34.6" departLane="0" departPos="3.78" departSpeed="11.11" arrivalPos="84.23" insertionChecks="none" speedFactor="1.044">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="26" type="t26" depart="37.0" departLane="0" departPos="4.56" departSpeed="9.91" arrivalPos="84.04" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="27" type="t27" depart="39.2" departLane="0" departPos="4.73" departSpeed="10.53" arrivalPos="83.41" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="28" type="t28" depart="42.7" departLane="0" departPos="4.19" departSpeed="9.40" arrivalPos="84.37" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="29" type="t29" depart="45.1" departLane="0" departPos="4.82" departSpeed="11.18" arrivalPos="83.48" insertionChecks="none" speedFactor="1.050">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="30" type="t30" depart="46.9" departLane="0" departPos="4.24" departSpeed="9.48" arrivalPos="83.72" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="31" type="t31" depart="47.3" departLane="0" departPos="4.21" departSpeed="10.69" arrivalPos="84.16" insertionChecks="none" speedFactor="1.004">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="32" type="t32" depart="49.0" departLane="0" departPos="3.73" departSpeed="8.79" arrivalPos="84.23" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="33" type="t33" depart="50.3" departLane="0" departPos="4.53" departSpeed="6.97" arrivalPos="83.75" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="34" type="t34" depart="52.2" departLane="0" departPos="4.02" departSpeed="10.40" arrivalPos="83.60" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="35" type="t35" depart="54.0" departLane="0" departPos="4.18" departSpeed="8.49" arrivalPos="83.96" insertionChecks="none" speedFactor="1.073">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="36" type="t36" depart="55.8" departLane="0" departPos="3.86" departSpeed="10.17" arrivalPos="83.77" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="37" type="t37" depart="59.8" departLane="0" departPos="4.39" departSpeed="11.07" arrivalPos="83.70" insertionChecks="none" speedFactor="1.040">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="38" type="t38" depart="62.8" departLane="0" departPos="3.92" departSpeed="10.89" arrivalPos="83.65" insertionChecks="none" speedFactor="1.023">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="39" type="t39" depart="69.1" departLane="0" departPos="4.07" departSpeed="10.98" arrivalPos="83.59" insertionChecks="none" speedFactor="1.031">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="40" type="t40" depart="71.8" departLane="0" departPos="4.42" departSpeed="9.95" arrivalPos="84.13" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="41" type="t41" depart="71.9" departLane="0" departPos="4.56" departSpeed="10.13" arrivalPos="83.26" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="42" type="t42" depart="72.7" departLane="0" departPos="3.82" departSpeed="11.40" arrivalPos="83.97" insertionChecks="none" speedFactor="1.071">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="43" type="t43" depart="75.9" departLane="0" departPos="4.58" departSpeed="9.78" arrivalPos="84.13" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="44" type="t44" depart="77.2" departLane="0" departPos="4.44" departSpeed="9.72" arrivalPos="84.08" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="45" type="t45" depart="81.0" departLane="0" departPos="3.92" departSpeed="11.75" arrivalPos="83.81" insertionChecks="none" speedFactor="1.104">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="46" type="t46" depart="84.2" departLane="0" departPos="4.75" departSpeed="12.16" arrivalPos="83.05" insertionChecks="none" speedFactor="1.142">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="47" type="t47" depart="85.8" departLane="0" departPos="3.95" departSpeed="11.10" arrivalPos="83.65" insertionChecks="none" speedFactor="1.043">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="48" type="t48" depart="86.6" departLane="0" departPos="4.24" departSpeed="12.14" arrivalPos="83.19" insertionChecks="none" speedFactor="1.140">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="49" type="t49" depart="86.8" departLane="0" departPos="4.34" departSpeed="10.38" arrivalPos="83.52" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="50" type="t50" depart="87.6" departLane="0" departPos="4.72" departSpeed="10.80" arrivalPos="83.14" insertionChecks="none" speedFactor="1.014">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="51" type="t51" depart="90.0" departLane="0" departPos="4.90" departSpeed="12.13" arrivalPos="83.58" insertionChecks="none" speedFactor="1.139">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="52" type="t52" depart="91.2" departLane="0" departPos="4.35" departSpeed="11.54" arrivalPos="84.00" insertionChecks="none" speedFactor="1.084">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="53" type="t53" depart="93.1" departLane="0" departPos="4.99" departSpeed="10.88" arrivalPos="83.47" insertionChecks="none" speedFactor="1.022">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="54" type="t54" depart="95.9" departLane="0" departPos="4.40" departSpeed="10.50" arrivalPos="83.79" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="55" type="t55" depart="96.6" departLane="0" departPos="4.41" departSpeed="12.62" arrivalPos="83.83" insertionChecks="none" speedFactor="1.185">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="56" type="t56" depart="97.8" departLane="0" departPos="4.28" departSpeed="10.31" arrivalPos="83.63" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="57" type="t57" depart="97.9" departLane="0" departPos="4.21" departSpeed="9.26" arrivalPos="83.67" insertionChecks="none" speedFactor="1.021">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="58" type="t58" depart="99.4" departLane="0" departPos="4.67" departSpeed="11.95" arrivalPos="83.20" insertionChecks="none" speedFactor="1.122">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="59" type="t59" depart="103.1" departLane="0" departPos="3.75" departSpeed="12.06" arrivalPos="84.55" insertionChecks="none" speedFactor="1.133">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="60" type="t60" depart="104.3" departLane="0" departPos="4.23" departSpeed="10.12" arrivalPos="84.24" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="61" type="t61" depart="104.9" departLane="0" departPos="4.40" departSpeed="10.82" arrivalPos="83.66" insertionChecks="none" speedFactor="1.016">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="62" type="t62" depart="105.8" departLane="0" departPos="4.36" departSpeed="9.13" arrivalPos="84.02" insertionChecks="none" speedFactor="1.087">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="63" type="t63" depart="106.5" departLane="0" departPos="4.30" departSpeed="11.90" arrivalPos="83.47" insertionChecks="none" speedFactor="1.117">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="64" type="t64" depart="109.1" departLane="0" departPos="3.97" departSpeed="10.62" arrivalPos="84.21" insertionChecks="none" speedFactor="1.112">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="65" type="t65" depart="109.8" departLane="0" departPos="4.22" departSpeed="9.93" arrivalPos="84.31" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="66" type="t66" depart="111.4" departLane="0" departPos="4.19" departSpeed="10.83" arrivalPos="83.58" insertionChecks="none" speedFactor="1.017">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="67" type="t67" depart="111.4" departLane="0" departPos="3.73" departSpeed="9.32" arrivalPos="84.22" insertionChecks="none" speedFactor="1.056">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="68" type="t68" depart="114.4" departLane="0" departPos="3.96" departSpeed="10.02" arrivalPos="84.35" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="69" type="t69" depart="117.1" departLane="0" departPos="3.96" departSpeed="11.02" arrivalPos="84.03" insertionChecks="none" speedFactor="1.035">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="70" type="t70" depart="118.2" departLane="0" departPos="4.44" departSpeed="12.80" arrivalPos="83.59" insertionChecks="none" speedFactor="1.202">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="71" type="t71" depart="121.1" departLane="0" departPos="4.07" departSpeed="12.33" arrivalPos="83.91" insertionChecks="none" speedFactor="1.158">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="72" type="t72" depart="122.7" departLane="0" departPos="4.75" departSpeed="11.14" arrivalPos="83.67" insertionChecks="none" speedFactor="1.046">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="73" type="t73" depart="125.6" departLane="0" departPos="4.39" departSpeed="10.44" arrivalPos="84.07" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="74" type="t74" depart="130.6" departLane="0" departPos="4.21" departSpeed="12.16" arrivalPos="83.42" insertionChecks="none" speedFactor="1.142">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="75" type="t75" depart="131.4" departLane="0" departPos="4.10" departSpeed="11.08" arrivalPos="83.44" insertionChecks="none" speedFactor="1.041">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="76" type="t76" depart="135.9" departLane="0" departPos="4.72" departSpeed="11.74" arrivalPos="83.50" insertionChecks="none" speedFactor="1.103">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="77" type="t77" depart="138.3" departLane="0" departPos="4.31" departSpeed="10.84" arrivalPos="83.61" insertionChecks="none" speedFactor="1.019">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="78" type="t78" depart="140.2" departLane="0" departPos="4.34" departSpeed="10.86" arrivalPos="84.13" insertionChecks="none" speedFactor="1.020">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="79" type="t79" depart="142.3" departLane="0" departPos="4.13" departSpeed="10.93" arrivalPos="83.61" insertionChecks="none" speedFactor="1.027">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="80" type="t80" depart="142.5" departLane="0" departPos="4.30" departSpeed="10.38" arrivalPos="83.88" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="81" type="t81" depart="146.1" departLane="0" departPos="4.35" departSpeed="9.95" arrivalPos="83.53" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="82" type="t82" depart="146.6" departLane="0" departPos="4.14" departSpeed="11.77" arrivalPos="84.02" insertionChecks="none" speedFactor="1.106">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="83" type="t83" depart="149.3" departLane="0" departPos="4.62" departSpeed="11.21" arrivalPos="83.55" insertionChecks="none" speedFactor="1.053">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="84" type="t84" depart="153.3" departLane="0" departPos="3.99" departSpeed="12.61" arrivalPos="84.11" insertionChecks="none" speedFactor="1.185">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="85" type="t85" depart="153.6" departLane="0" departPos="4.47" departSpeed="10.55" arrivalPos="83.37" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="86" type="t86" depart="155.3" departLane="0" departPos="5.09" departSpeed="8.13" arrivalPos="83.27" insertionChecks="none" speedFactor="1.017">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="87" type="t87" depart="156.2" departLane="0" departPos="4.93" departSpeed="10.88" arrivalPos="83.62" insertionChecks="none" speedFactor="1.022">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="88" type="t88" depart="163.3" departLane="0" departPos="4.12" departSpeed="11.76" arrivalPos="83.82" insertionChecks="none" speedFactor="1.105">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="89" type="t89" depart="167.3" departLane="0" departPos="4.70" departSpeed="10.97" arrivalPos="83.54" insertionChecks="none" speedFactor="1.030">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="90" type="t90" depart="168.8" departLane="0" departPos="4.36" departSpeed="10.74" arrivalPos="83.51" insertionChecks="none" speedFactor="1.123">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="91" type="t91" depart="171.1" departLane="0" departPos="4.69" departSpeed="10.02" arrivalPos="83.19" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="92" type="t92" depart="174.8" departLane="0" departPos="4.72" departSpeed="10.25" arrivalPos="83.53" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="93" type="t93" depart="175.7" departLane="0" departPos="4.97" departSpeed="10.48" arrivalPos="83.47" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="94" type="t94" depart="178.2" departLane="0" departPos="4.64" departSpeed="11.11" arrivalPos="83.64" insertionChecks="none" speedFactor="1.044">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="95" type="t95" depart="181.6" departLane="0" departPos="4.37" departSpeed="10.80" arrivalPos="84.29" insertionChecks="none" speedFactor="1.014">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="96" type="t96" depart="182.5" departLane="0" departPos="4.19" departSpeed="10.96" arrivalPos="83.49" insertionChecks="none" speedFactor="1.029">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="97" type="t97" depart="183.0" departLane="0" departPos="4.47" departSpeed="8.95" arrivalPos="83.77" insertionChecks="none" speedFactor="1.007">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="98" type="t98" depart="187.2" departLane="0" departPos="4.32" departSpeed="11.24" arrivalPos="83.94" insertionChecks="none" speedFactor="1.055">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="99" type="t99" depart="188.3" departLane="0" departPos="3.61" departSpeed="10.06" arrivalPos="84.51" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="100" type="t100" depart="190.5" departLane="0" departPos="4.35" departSpeed="11.19" arrivalPos="83.41" insertionChecks="none" speedFactor="1.051">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="101" type="t101" depart="196.4" departLane="0" departPos="4.18" departSpeed="10.29" arrivalPos="84.20" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="102" type="t102" depart="200.4" departLane="0" departPos="4.62" departSpeed="11.99" arrivalPos="83.54" insertionChecks="none" speedFactor="1.126">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="103" type="t103" depart="200.9" departLane="0" departPos="4.36" departSpeed="10.31" arrivalPos="83.88" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="104" type="t104" depart="204.1" departLane="0" departPos="4.41" departSpeed="10.58" arrivalPos="84.03" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="105" type="t105" depart="204.8" departLane="0" departPos="4.47" departSpeed="12.20" arrivalPos="83.90" insertionChecks="none" speedFactor="1.146">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="106" type="t106" depart="204.9" departLane="0" departPos="4.01" departSpeed="10.10" arrivalPos="84.10" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="107" type="t107" depart="205.4" departLane="0" departPos="4.50" departSpeed="8.22" arrivalPos="83.39" insertionChecks="none" speedFactor="1.058">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="108" type="t108" depart="211.8" departLane="0" departPos="4.49" departSpeed="12.01" arrivalPos="84.05" insertionChecks="none" speedFactor="1.128">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="109" type="t109" depart="212.6" departLane="0" departPos="4.60" departSpeed="10.82" arrivalPos="83.92" insertionChecks="none" speedFactor="1.016">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="110" type="t110" depart="213.6" departLane="0" departPos="4.32" departSpeed="11.16" arrivalPos="84.17" insertionChecks="none" speedFactor="1.048">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="111" type="t111" depart="215.3" departLane="0" departPos="5.30" departSpeed="12.11" arrivalPos="82.69" insertionChecks="none" speedFactor="1.260">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="112" type="t112" depart="215.5" departLane="0" departPos="4.26" departSpeed="10.19" arrivalPos="83.83" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="113" type="t113" depart="221.0" departLane="0" departPos="3.91" departSpeed="10.48" arrivalPos="83.68" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="114" type="t114" depart="222.3" departLane="0" departPos="4.40" departSpeed="12.40" arrivalPos="83.42" insertionChecks="none" speedFactor="1.164">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="115" type="t115" depart="231.1" departLane="0" departPos="3.63" departSpeed="10.90" arrivalPos="83.67" insertionChecks="none" speedFactor="1.024">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="116" type="t116" depart="232.9" departLane="0" departPos="4.41" departSpeed="10.63" arrivalPos="83.25" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="117" type="t117" depart="233.5" departLane="0" departPos="4.39" departSpeed="12.32" arrivalPos="83.65" insertionChecks="none" speedFactor="1.157">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="118" type="t118" depart="234.5" departLane="0" departPos="4.69" departSpeed="11.24" arrivalPos="84.13" insertionChecks="none" speedFactor="1.055">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="119" type="t119" depart="236.4" departLane="0" departPos="4.15" departSpeed="10.58" arrivalPos="84.33" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="120" type="t120" depart="240.5" departLane="0" departPos="4.43" departSpeed="10.58" arrivalPos="84.17" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="121" type="t121" depart="242.8" departLane="0" departPos="4.10" departSpeed="10.00" arrivalPos="83.55" insertionChecks="none" speedFactor="1.068">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="122" type="t122" depart="249.2" departLane="0" departPos="3.99" departSpeed="11.07" arrivalPos="83.73" insertionChecks="none" speedFactor="1.040">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="123" type="t123" depart="249.2" departLane="0" departPos="4.32" departSpeed="11.24" arrivalPos="83.28" insertionChecks="none" speedFactor="1.055">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="124" type="t124" depart="250.9" departLane="0" departPos="4.32" departSpeed="11.71" arrivalPos="83.23" insertionChecks="none" speedFactor="1.243">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="125" type="t125" depart="251.0" departLane="0" departPos="4.71" departSpeed="11.19" arrivalPos="84.10" insertionChecks="none" speedFactor="1.051">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="126" type="t126" depart="252.2" departLane="0" departPos="4.78" departSpeed="11.44" arrivalPos="83.40" insertionChecks="none" speedFactor="1.074">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="127" type="t127" depart="255.7" departLane="0" departPos="4.09" departSpeed="9.88" arrivalPos="83.64" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="128" type="t128" depart="256.1" departLane="0" departPos="4.61" departSpeed="10.87" arrivalPos="83.83" insertionChecks="none" speedFactor="1.021">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="129" type="t129" depart="261.8" departLane="0" departPos="4.65" departSpeed="11.06" arrivalPos="83.89" insertionChecks="none" speedFactor="1.038">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="130" type="t130" depart="264.6" departLane="0" departPos="4.16" departSpeed="10.54" arrivalPos="84.33" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="131" type="t131" depart="267.5" departLane="0" departPos="4.80" departSpeed="10.23" arrivalPos="84.00" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="132" type="t132" depart="269.2" departLane="0" departPos="4.78" departSpeed="10.17" arrivalPos="83.96" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="133" type="t133" depart="270.9" departLane="0" departPos="4.44" departSpeed="11.99" arrivalPos="83.86" insertionChecks="none" speedFactor="1.126">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="134" type="t134" depart="273.3" departLane="0" departPos="4.06" departSpeed="11.96" arrivalPos="74.49" insertionChecks="none" speedFactor="1.123">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="135" type="t135" depart="277.3" departLane="0" departPos="3.99" departSpeed="11.72" arrivalPos="40.16" insertionChecks="none" speedFactor="1.100">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="136" type="t136" depart="278.7" departLane="0" departPos="4.43" departSpeed="10.38" arrivalPos="2.67" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="137" type="t137" depart="283.1" departLane="0" departPos="4.96" departSpeed="11.05" arrivalPos="0.18" insertionChecks="none" speedFactor="1.037">
    <route edges="30024 30025 30031"/>
  </vehicle>
  <vehicle id="138" type="t138" depart="288.2" departLane="0" departPos="4.10" departSpeed="9.45" arrivalPos="12.09" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015"/>
  </vehicle>
  <vehicle id="139" type="t139" depart="289.4" departLane="0" departPos="4.89" departSpeed="10.51" arrivalPos="79.48" insertionChecks="none" speedFactor="1.000">
    <route edges="30024"/>
  </vehicle>
  <vehicle id="140" type="t140" depart="289.7" departLane="0" departPos="4.54" departSpeed="6.29" arrivalPos="84.80" insertionChecks="none" speedFactor="1.000">
    <route edges="30008"/>
  </vehicle>
  <vehicle id="141" type="t141" depart="289.8" departLane="0" departPos="4.94" departSpeed="11.06" arrivalPos="12.31" insertionChecks="none" speedFactor="1.038">
    <route edges="30000 30001 30007"/>
  </vehicle>
  <vehicle id="142" type="t142" depart="292.1" departLane="0" departPos="3.67" departSpeed="9.31" arrivalPos="70.93" insertionChecks="none" speedFactor="1.000">
    <route edges="30008"/>
  </vehicle>
  <vehicle id="143" type="t143" depart="294.2" departLane="0" departPos="4.59" departSpeed="12.39" arrivalPos="73.17" insertionChecks="none" speedFactor="1.163">
    <route edges="30000"/>
  </vehicle>
  <vehicle id="144" type="t144" depart="294.8" departLane="0" departPos="3.95" departSpeed="11.56" arrivalPos="57.12" insertionChecks="none" speedFactor="1.086">
    <route edges="30024"/>
  </vehicle>
  <vehicle id="145" type="t145" depart="298.5" departLane="0" departPos="4.89" departSpeed="11.32" arrivalPos="19.29" insertionChecks="none" speedFactor="1.064">
    <route edges="30024"/>
  </vehicle>
</routes>
