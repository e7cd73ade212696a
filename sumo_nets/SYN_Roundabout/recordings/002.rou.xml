<?xml version='1.0' encoding='UTF-8'?>
<routes>
  <vType id="t1" length="4.24" width="1.70" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t2" length="4.67" width="1.77" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t3" length="4.99" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t4" length="4.86" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t5" length="4.95" width="1.90" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t6" length="4.69" width="1.75" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t7" length="4.54" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t8" length="4.48" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t9" length="4.93" width="1.96" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t10" length="4.82" width="1.83" maxSpeed="15.48" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t11" length="4.74" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t12" length="4.84" width="1.94" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t13" length="4.27" width="1.74" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t14" length="4.11" width="1.77" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t15" length="4.55" width="1.73" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t16" length="4.18" width="1.74" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t17" length="4.45" width="1.76" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t18" length="4.36" width="1.74" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t19" length="4.64" width="1.85" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t20" length="5.30" width="1.93" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t21" length="4.47" width="1.79" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t22" length="4.47" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t23" length="4.59" width="1.73" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t24" length="4.67" width="1.84" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t25" length="5.42" width="2.09" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t26" length="4.30" width="1.76" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t27" length="4.37" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t28" length="4.86" width="1.92" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t29" length="4.57" width="1.86" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t30" length="4.78" width="1.82" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t31" length="4.92" width="1.86" maxSpeed="15.42" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t32" length="4.12" width="1.68" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t33" length="4.35" width="1.68" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t34" length="4.29" width="1.75" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t35" length="4.92" width="1.95" maxSpeed="15.94" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t36" length="4.54" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t37" length="5.03" width="1.91" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t38" length="4.46" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t39" length="4.72" width="1.90" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t40" length="4.49" width="1.75" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t41" length="4.82" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t42" length="5.04" width="1.92" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t43" length="4.79" width="1.88" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t44" length="5.10" width="2.00" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t45" length="4.85" width="1.89" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t46" length="4.64" width="1.84" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t47" length="5.24" width="1.99" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t48" length="3.88" width="1.60" maxSpeed="15.12" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t49" length="5.16" width="2.05" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t50" length="4.77" width="1.84" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t51" length="4.39" width="1.89" maxSpeed="15.46" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t52" length="4.41" width="1.74" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t53" length="4.76" width="1.82" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t54" length="4.54" width="1.85" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t55" length="4.77" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t56" length="4.61" width="1.86" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t57" length="3.98" width="1.69" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t58" length="3.80" width="1.61" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t59" length="5.04" width="1.91" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t60" length="5.50" width="2.05" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t61" length="3.94" width="1.71" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t62" length="3.80" width="1.62" maxSpeed="15.35" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t63" length="5.14" width="1.95" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t64" length="4.33" width="1.72" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t65" length="4.37" width="1.71" maxSpeed="15.25" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t66" length="5.02" width="1.91" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t67" length="4.26" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t68" length="4.31" width="1.65" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t69" length="4.41" width="1.77" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t70" length="5.04" width="1.96" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t71" length="4.40" width="1.66" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t72" length="4.82" width="1.91" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t73" length="5.05" width="1.97" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t74" length="4.04" width="1.70" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t75" length="5.32" width="2.10" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t76" length="4.88" width="1.93" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t77" length="4.30" width="1.82" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t78" length="4.61" width="1.79" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t79" length="4.90" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t80" length="4.70" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t81" length="4.68" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t82" length="4.04" width="1.68" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t83" length="4.46" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t84" length="5.04" width="2.01" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t85" length="4.37" width="1.85" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t86" length="4.47" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t87" length="4.46" width="1.82" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t88" length="4.64" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t89" length="4.46" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t90" length="4.91" width="1.98" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t91" length="5.00" width="2.00" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t92" length="4.21" width="1.69" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t93" length="4.48" width="1.89" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t94" length="5.32" width="1.96" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t95" length="4.55" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t96" length="4.36" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t97" length="5.27" width="1.98" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t98" length="4.17" width="1.69" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t99" length="4.41" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t100" length="4.51" width="1.86" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t101" length="4.94" width="1.97" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t102" length="4.14" width="1.60" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t103" length="4.54" width="1.76" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t104" length="4.42" width="1.74" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t105" length="4.29" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t106" length="4.86" width="1.96" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t107" length="4.18" width="1.71" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t108" length="4.61" width="1.76" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t109" length="4.33" width="1.74" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t110" length="5.21" width="1.98" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t111" length="4.65" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t112" length="4.79" width="1.82" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t113" length="5.42" width="2.09" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t114" length="4.60" width="1.76" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t115" length="4.19" width="1.74" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t116" length="4.94" width="1.88" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t117" length="4.37" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t118" length="4.91" width="1.86" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t119" length="4.69" width="1.91" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t120" length="4.87" width="1.82" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t121" length="5.03" width="1.93" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t122" length="4.97" width="1.89" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t123" length="4.52" width="1.77" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t124" length="4.53" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t125" length="4.37" width="1.75" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t126" length="4.10" width="1.66" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t127" length="4.04" width="1.66" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t128" length="4.72" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t129" length="4.96" width="1.94" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t130" length="4.82" width="1.74" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t131" length="4.74" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t132" length="4.66" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t133" length="5.28" width="2.05" maxSpeed="15.14" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t134" length="4.72" width="1.82" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t135" length="4.23" width="1.73" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t136" length="4.47" width="1.74" maxSpeed="15.19" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t137" length="4.69" width="1.94" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t138" length="4.83" width="1.91" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t139" length="4.81" width="1.96" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t140" length="4.10" width="1.72" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t141" length="4.56" width="1.77" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t142" length="4.12" width="1.86" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t143" length="4.08" width="1.60" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t144" length="4.75" width="1.82" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t145" length="3.99" width="1.73" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t146" length="4.96" width="1.98" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t147" length="4.33" width="1.75" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t148" length="4.38" width="1.74" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t149" length="4.72" width="1.89" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t150" length="5.03" width="1.84" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t151" length="4.83" width="1.89" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vehicle id="1" type="t1" depart="2.1" departLane="0" departPos="4.04" departSpeed="12.49" arrivalPos="83.99" insertionChecks="none" speedFactor="1.173">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="2" type="t2" depart="3.3" departLane="0" departPos="4.47" departSpeed="12.24" arrivalPos="84.03" insertionChecks="none" speedFactor="1.150">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="3" type="t3" depart="3.8" departLane="0" departPos="4.79" departSpeed="11.59" arrivalPos="83.50" insertionChecks="none" speedFactor="1.089">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="4" type="t4" depart="4.1" departLane="0" departPos="4.66" departSpeed="12.23" arrivalPos="83.35" insertionChecks="none" speedFactor="1.149">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="5" type="t5" depart="11.5" departLane="0" departPos="4.75" departSpeed="10.77" arrivalPos="83.55" insertionChecks="none" speedFactor="1.011">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="6" type="t6" depart="13.4" departLane="0" departPos="4.49" departSpeed="10.11" arrivalPos="84.00" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="7" type="t7" depart="14.1" departLane="0" departPos="4.34" departSpeed="12.43" arrivalPos="83.97" insertionChecks="none" speedFactor="1.168">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="8" type="t8" depart="17.5" departLane="0" departPos="4.28" departSpeed="11.59" arrivalPos="84.22" insertionChecks="none" speedFactor="1.089">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="9" type="t9" depart="17.6" departLane="0" departPos="4.73" departSpeed="10.17" arrivalPos="83.15" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="10" type="t10" depart="19.0" departLane="0" departPos="4.62" departSpeed="9.26" arrivalPos="83.41" insertionChecks="none" speedFactor="1.212">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="11" type="t11" depart="21.4" departLane="0" departPos="4.54" departSpeed="9.01" arrivalPos="83.78" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="12" type="t12" depart="21.8" departLane="0" departPos="4.64" departSpeed="11.47" arrivalPos="83.41" insertionChecks="none" speedFactor="1.077">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="13" type="t13" depart="25.2" departLane="0" departPos="4.07" departSpeed="10.59" arrivalPos="83.42" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="14" type="t14" depart="25.3" departLane="0" departPos="3.91" departSpeed="12.01" arrivalPos="83.90" insertionChecks="none" speedFactor="1.128">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="15" type="t15" depart="30.0" departLane="0" departPos="4.35" departSpeed="11.22" arrivalPos="83.69" insertionChecks="none" speedFactor="1.054">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="16" type="t16" depart="31.4" departLane="0" departPos="3.98" departSpeed="11.39" arrivalPos="83.92" insertionChecks="none" speedFactor="1.070">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="17" type="t17" depart="31.7" departLane="0" departPos="4.25" departSpeed="9.50" arrivalPos="83.92" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="18" type="t18" depart="32.0" departLane="0" departPos="4.16" departSpeed="12.49" arrivalPos="83.31" insertionChecks="none" speedFactor="1.173">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="19" type="t19" depart="35.9" departLane="0" departPos="4.44" departSpeed="12.24" arrivalPos="83.53" insertionChecks="none" speedFactor="1.150">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="20" type="t20" depart="39.4" departLane="0" departPos="5.10" departSpeed="11.87" arrivalPos="83.15" insertionChecks="none" speedFactor="1.115">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="21" type="t21" depart="41.5" departLane="0" departPos="4.27" departSpeed="10.24" arrivalPos="84.31" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="22" type="t22" depart="42.3" departLane="0" departPos="4.27" departSpeed="10.25" arrivalPos="83.43" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="23" type="t23" depart="42.6" departLane="0" departPos="4.39" departSpeed="11.34" arrivalPos="83.28" insertionChecks="none" speedFactor="1.065">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="24" type="t24" depart="44.2" departLane="0" departPos="4.47" departSpeed="10.07" arrivalPos="83.65" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="25" type="t25" depart="47.8" departLane="0" departPos="5.22" departSpeed="10.88" arrivalPos="83.62" insertionChecks="none" speedFactor="1.022">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="26" type="t26" depart="55.0" departLane="0" departPos="4.10" departSpeed="10.05" arrivalPos="84.36" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="27" type="t27" depart="55.2" departLane="0" departPos="4.17" departSpeed="9.93" arrivalPos="83.59" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="28" type="t28" depart="57.6" departLane="0" departPos="4.66" departSpeed="11.76" arrivalPos="84.13" insertionChecks="none" speedFactor="1.105">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="29" type="t29" depart="59.0" departLane="0" departPos="4.37" departSpeed="10.82" arrivalPos="84.06" insertionChecks="none" speedFactor="1.016">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="30" type="t30" depart="60.8" departLane="0" departPos="4.58" departSpeed="11.09" arrivalPos="83.32" insertionChecks="none" speedFactor="1.091">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="31" type="t31" depart="68.2" departLane="0" departPos="4.72" departSpeed="12.85" arrivalPos="83.52" insertionChecks="none" speedFactor="1.206">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="32" type="t32" depart="71.1" departLane="0" departPos="3.92" departSpeed="11.30" arrivalPos="84.09" insertionChecks="none" speedFactor="1.062">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="33" type="t33" depart="72.8" departLane="0" departPos="4.15" departSpeed="12.22" arrivalPos="83.24" insertionChecks="none" speedFactor="1.148">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="34" type="t34" depart="73.4" departLane="0" departPos="4.09" departSpeed="10.93" arrivalPos="84.31" insertionChecks="none" speedFactor="1.027">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="35" type="t35" depart="75.7" departLane="0" departPos="4.72" departSpeed="13.28" arrivalPos="83.47" insertionChecks="none" speedFactor="1.247">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="36" type="t36" depart="76.5" departLane="0" departPos="4.34" departSpeed="10.90" arrivalPos="83.83" insertionChecks="none" speedFactor="1.024">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="37" type="t37" depart="77.2" departLane="0" departPos="4.83" departSpeed="10.32" arrivalPos="83.48" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="38" type="t38" depart="77.6" departLane="0" departPos="4.26" departSpeed="11.14" arrivalPos="83.30" insertionChecks="none" speedFactor="1.083">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="39" type="t39" depart="81.1" departLane="0" departPos="4.52" departSpeed="11.29" arrivalPos="83.41" insertionChecks="none" speedFactor="1.060">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="40" type="t40" depart="82.5" departLane="0" departPos="4.29" departSpeed="10.42" arrivalPos="83.79" insertionChecks="none" speedFactor="1.035">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="41" type="t41" depart="83.6" departLane="0" departPos="4.62" departSpeed="11.08" arrivalPos="83.70" insertionChecks="none" speedFactor="1.041">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="42" type="t42" depart="84.7" departLane="0" departPos="4.84" departSpeed="10.73" arrivalPos="83.90" insertionChecks="none" speedFactor="1.008">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="43" type="t43" depart="86.8" departLane="0" departPos="4.59" departSpeed="12.12" arrivalPos="83.69" insertionChecks="none" speedFactor="1.138">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="44" type="t44" depart="89.0" departLane="0" departPos="4.90" departSpeed="10.50" arrivalPos="83.87" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="45" type="t45" depart="90.9" departLane="0" departPos="4.65" departSpeed="10.79" arrivalPos="83.74" insertionChecks="none" speedFactor="1.148">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="46" type="t46" depart="91.6" departLane="0" departPos="4.44" departSpeed="10.39" arrivalPos="84.22" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="47" type="t47" depart="91.7" departLane="0" departPos="5.04" departSpeed="11.43" arrivalPos="83.41" insertionChecks="none" speedFactor="1.073">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="48" type="t48" depart="92.9" departLane="0" departPos="3.68" departSpeed="12.60" arrivalPos="83.66" insertionChecks="none" speedFactor="1.183">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="49" type="t49" depart="94.0" departLane="0" departPos="4.96" departSpeed="11.58" arrivalPos="82.87" insertionChecks="none" speedFactor="1.088">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="50" type="t50" depart="98.2" departLane="0" departPos="4.57" departSpeed="12.20" arrivalPos="83.58" insertionChecks="none" speedFactor="1.146">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="51" type="t51" depart="99.9" departLane="0" departPos="4.19" departSpeed="11.29" arrivalPos="83.63" insertionChecks="none" speedFactor="1.210">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="52" type="t52" depart="101.5" departLane="0" departPos="4.21" departSpeed="11.64" arrivalPos="84.17" insertionChecks="none" speedFactor="1.093">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="53" type="t53" depart="101.7" departLane="0" departPos="4.56" departSpeed="10.84" arrivalPos="83.93" insertionChecks="none" speedFactor="1.019">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="54" type="t54" depart="105.7" departLane="0" departPos="4.34" departSpeed="11.19" arrivalPos="83.77" insertionChecks="none" speedFactor="1.051">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="55" type="t55" depart="106.7" departLane="0" departPos="4.57" departSpeed="10.54" arrivalPos="83.32" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="56" type="t56" depart="110.8" departLane="0" departPos="4.41" departSpeed="9.46" arrivalPos="83.61" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="57" type="t57" depart="112.2" departLane="0" departPos="3.78" departSpeed="11.81" arrivalPos="84.52" insertionChecks="none" speedFactor="1.109">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="58" type="t58" depart="115.1" departLane="0" departPos="3.60" departSpeed="10.75" arrivalPos="83.69" insertionChecks="none" speedFactor="1.010">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="59" type="t59" depart="117.5" departLane="0" departPos="4.84" departSpeed="10.82" arrivalPos="83.50" insertionChecks="none" speedFactor="1.016">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="60" type="t60" depart="120.1" departLane="0" departPos="5.30" departSpeed="11.44" arrivalPos="83.24" insertionChecks="none" speedFactor="1.074">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="61" type="t61" depart="121.0" departLane="0" departPos="3.74" departSpeed="11.22" arrivalPos="84.32" insertionChecks="none" speedFactor="1.054">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="62" type="t62" depart="126.5" departLane="0" departPos="3.60" departSpeed="12.79" arrivalPos="84.25" insertionChecks="none" speedFactor="1.201">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="63" type="t63" depart="127.9" departLane="0" departPos="4.94" departSpeed="11.01" arrivalPos="83.70" insertionChecks="none" speedFactor="1.159">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="64" type="t64" depart="130.8" departLane="0" departPos="4.13" departSpeed="10.63" arrivalPos="83.93" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="65" type="t65" depart="130.9" departLane="0" departPos="4.17" departSpeed="12.71" arrivalPos="83.40" insertionChecks="none" speedFactor="1.194">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="66" type="t66" depart="132.4" departLane="0" departPos="4.82" departSpeed="9.52" arrivalPos="83.40" insertionChecks="none" speedFactor="1.011">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="67" type="t67" depart="132.8" departLane="0" departPos="4.06" departSpeed="11.27" arrivalPos="83.51" insertionChecks="none" speedFactor="1.058">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="68" type="t68" depart="136.2" departLane="0" departPos="4.11" departSpeed="10.86" arrivalPos="83.88" insertionChecks="none" speedFactor="1.020">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="69" type="t69" depart="137.0" departLane="0" departPos="4.21" departSpeed="11.44" arrivalPos="83.86" insertionChecks="none" speedFactor="1.074">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="70" type="t70" depart="138.7" departLane="0" departPos="4.84" departSpeed="11.18" arrivalPos="83.23" insertionChecks="none" speedFactor="1.050">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="71" type="t71" depart="139.8" departLane="0" departPos="4.20" departSpeed="10.78" arrivalPos="84.33" insertionChecks="none" speedFactor="1.012">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="72" type="t72" depart="145.2" departLane="0" departPos="4.62" departSpeed="9.41" arrivalPos="83.80" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="73" type="t73" depart="147.2" departLane="0" departPos="4.85" departSpeed="8.38" arrivalPos="83.50" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="74" type="t74" depart="147.5" departLane="0" departPos="3.84" departSpeed="12.01" arrivalPos="83.99" insertionChecks="none" speedFactor="1.128">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="75" type="t75" depart="151.5" departLane="0" departPos="5.12" departSpeed="11.49" arrivalPos="83.77" insertionChecks="none" speedFactor="1.079">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="76" type="t76" depart="151.8" departLane="0" departPos="4.68" departSpeed="11.40" arrivalPos="83.13" insertionChecks="none" speedFactor="1.071">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="77" type="t77" depart="156.8" departLane="0" departPos="4.10" departSpeed="12.30" arrivalPos="83.66" insertionChecks="none" speedFactor="1.155">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="78" type="t78" depart="157.5" departLane="0" departPos="4.41" departSpeed="11.17" arrivalPos="83.80" insertionChecks="none" speedFactor="1.049">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="79" type="t79" depart="157.9" departLane="0" departPos="4.70" departSpeed="10.61" arrivalPos="83.66" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="80" type="t80" depart="158.1" departLane="0" departPos="4.50" departSpeed="11.68" arrivalPos="83.79" insertionChecks="none" speedFactor="1.097">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="81" type="t81" depart="159.1" departLane="0" departPos="4.48" departSpeed="11.35" arrivalPos="84.05" insertionChecks="none" speedFactor="1.066">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="82" type="t82" depart="160.6" departLane="0" departPos="3.84" departSpeed="10.86" arrivalPos="83.86" insertionChecks="none" speedFactor="1.020">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="83" type="t83" depart="162.5" departLane="0" departPos="4.26" departSpeed="11.54" arrivalPos="83.38" insertionChecks="none" speedFactor="1.084">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="84" type="t84" depart="162.7" departLane="0" departPos="4.84" departSpeed="11.58" arrivalPos="83.87" insertionChecks="none" speedFactor="1.088">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="85" type="t85" depart="168.7" departLane="0" departPos="4.17" departSpeed="10.42" arrivalPos="84.36" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="86" type="t86" depart="171.1" departLane="0" departPos="4.27" departSpeed="11.10" arrivalPos="83.36" insertionChecks="none" speedFactor="1.043">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="87" type="t87" depart="174.7" departLane="0" departPos="4.26" departSpeed="11.40" arrivalPos="83.59" insertionChecks="none" speedFactor="1.071">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="88" type="t88" depart="175.5" departLane="0" departPos="4.44" departSpeed="10.53" arrivalPos="83.32" insertionChecks="none" speedFactor="1.042">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="89" type="t89" depart="176.3" departLane="0" departPos="4.26" departSpeed="10.64" arrivalPos="84.22" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="90" type="t90" depart="181.6" departLane="0" departPos="4.71" departSpeed="12.26" arrivalPos="83.12" insertionChecks="none" speedFactor="1.152">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="91" type="t91" depart="181.7" departLane="0" departPos="4.80" departSpeed="11.52" arrivalPos="83.99" insertionChecks="none" speedFactor="1.082">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="92" type="t92" depart="182.9" departLane="0" departPos="4.01" departSpeed="9.66" arrivalPos="84.13" insertionChecks="none" speedFactor="1.139">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="93" type="t93" depart="183.8" departLane="0" departPos="4.28" departSpeed="12.36" arrivalPos="83.97" insertionChecks="none" speedFactor="1.161">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="94" type="t94" depart="184.8" departLane="0" departPos="5.12" departSpeed="10.46" arrivalPos="83.76" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="95" type="t95" depart="185.3" departLane="0" departPos="4.35" departSpeed="7.23" arrivalPos="84.09" insertionChecks="none" speedFactor="1.013">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="96" type="t96" depart="188.7" departLane="0" departPos="4.16" departSpeed="8.30" arrivalPos="83.48" insertionChecks="none" speedFactor="1.121">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="97" type="t97" depart="189.4" departLane="0" departPos="5.07" departSpeed="10.48" arrivalPos="83.02" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="98" type="t98" depart="191.1" departLane="0" departPos="3.97" departSpeed="6.65" arrivalPos="84.35" insertionChecks="none" speedFactor="1.010">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="99" type="t99" depart="192.3" departLane="0" departPos="4.21" departSpeed="10.08" arrivalPos="83.56" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="100" type="t100" depart="193.0" departLane="0" departPos="4.31" departSpeed="10.48" arrivalPos="84.23" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="101" type="t101" depart="194.0" departLane="0" departPos="4.74" departSpeed="7.77" arrivalPos="84.07" insertionChecks="none" speedFactor="1.003">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="102" type="t102" depart="195.5" departLane="0" departPos="3.94" departSpeed="10.80" arrivalPos="83.96" insertionChecks="none" speedFactor="1.014">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="103" type="t103" depart="197.6" departLane="0" departPos="4.34" departSpeed="11.86" arrivalPos="84.13" insertionChecks="none" speedFactor="1.114">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="104" type="t104" depart="203.3" departLane="0" departPos="4.22" departSpeed="11.20" arrivalPos="83.75" insertionChecks="none" speedFactor="1.052">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="105" type="t105" depart="204.7" departLane="0" departPos="4.09" departSpeed="11.30" arrivalPos="83.61" insertionChecks="none" speedFactor="1.062">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="106" type="t106" depart="205.7" departLane="0" departPos="4.66" departSpeed="10.06" arrivalPos="83.87" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="107" type="t107" depart="208.2" departLane="0" departPos="3.98" departSpeed="10.87" arrivalPos="84.34" insertionChecks="none" speedFactor="1.021">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="108" type="t108" depart="210.7" departLane="0" departPos="4.41" departSpeed="11.58" arrivalPos="84.02" insertionChecks="none" speedFactor="1.088">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="109" type="t109" depart="219.6" departLane="0" departPos="4.13" departSpeed="11.68" arrivalPos="83.27" insertionChecks="none" speedFactor="1.097">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="110" type="t110" depart="222.2" departLane="0" departPos="5.01" departSpeed="10.93" arrivalPos="83.86" insertionChecks="none" speedFactor="1.027">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="111" type="t111" depart="223.7" departLane="0" departPos="4.45" departSpeed="10.65" arrivalPos="84.03" insertionChecks="none" speedFactor="1.001">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="112" type="t112" depart="224.2" departLane="0" departPos="4.59" departSpeed="9.17" arrivalPos="84.07" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="113" type="t113" depart="226.7" departLane="0" departPos="5.22" departSpeed="8.94" arrivalPos="83.13" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="114" type="t114" depart="230.8" departLane="0" departPos="4.40" departSpeed="11.48" arrivalPos="83.87" insertionChecks="none" speedFactor="1.078">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="115" type="t115" depart="231.3" departLane="0" departPos="3.99" departSpeed="9.63" arrivalPos="83.58" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="116" type="t116" depart="235.3" departLane="0" departPos="4.74" departSpeed="11.64" arrivalPos="83.14" insertionChecks="none" speedFactor="1.093">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="117" type="t117" depart="238.2" departLane="0" departPos="4.17" departSpeed="9.96" arrivalPos="84.22" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="118" type="t118" depart="239.3" departLane="0" departPos="4.71" departSpeed="12.00" arrivalPos="84.12" insertionChecks="none" speedFactor="1.127">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="119" type="t119" depart="243.7" departLane="0" departPos="4.49" departSpeed="9.77" arrivalPos="83.70" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="120" type="t120" depart="245.9" departLane="0" departPos="4.67" departSpeed="10.38" arrivalPos="83.78" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="121" type="t121" depart="247.1" departLane="0" departPos="4.83" departSpeed="11.47" arrivalPos="83.33" insertionChecks="none" speedFactor="1.077">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="122" type="t122" depart="250.1" departLane="0" departPos="4.77" departSpeed="12.24" arrivalPos="83.27" insertionChecks="none" speedFactor="1.150">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="123" type="t123" depart="251.2" departLane="0" departPos="4.32" departSpeed="11.07" arrivalPos="84.12" insertionChecks="none" speedFactor="1.039">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="124" type="t124" depart="251.5" departLane="0" departPos="4.33" departSpeed="11.53" arrivalPos="83.56" insertionChecks="none" speedFactor="1.083">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="125" type="t125" depart="254.2" departLane="0" departPos="4.17" departSpeed="10.14" arrivalPos="84.05" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="126" type="t126" depart="255.5" departLane="0" departPos="3.90" departSpeed="9.06" arrivalPos="84.18" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="127" type="t127" depart="256.0" departLane="0" departPos="3.84" departSpeed="11.53" arrivalPos="83.55" insertionChecks="none" speedFactor="1.083">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="128" type="t128" depart="257.3" departLane="0" departPos="4.52" departSpeed="10.01" arrivalPos="83.44" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="129" type="t129" depart="258.1" departLane="0" departPos="4.76" departSpeed="8.89" arrivalPos="83.91" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="130" type="t130" depart="259.2" departLane="0" departPos="4.62" departSpeed="11.35" arrivalPos="83.77" insertionChecks="none" speedFactor="1.066">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="131" type="t131" depart="259.5" departLane="0" departPos="4.54" departSpeed="6.23" arrivalPos="83.21" insertionChecks="none" speedFactor="1.053">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="132" type="t132" depart="261.1" departLane="0" departPos="4.46" departSpeed="9.94" arrivalPos="83.67" insertionChecks="none" speedFactor="1.032">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="133" type="t133" depart="265.0" departLane="0" departPos="5.08" departSpeed="12.14" arrivalPos="83.63" insertionChecks="none" speedFactor="1.185">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="134" type="t134" depart="268.3" departLane="0" departPos="4.52" departSpeed="11.24" arrivalPos="83.32" insertionChecks="none" speedFactor="1.055">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="135" type="t135" depart="271.6" departLane="0" departPos="4.03" departSpeed="10.90" arrivalPos="49.04" insertionChecks="none" speedFactor="1.024">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="136" type="t136" depart="275.1" departLane="0" departPos="4.27" departSpeed="12.66" arrivalPos="77.31" insertionChecks="none" speedFactor="1.189">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="137" type="t137" depart="277.8" departLane="0" departPos="4.49" departSpeed="10.38" arrivalPos="3.45" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031"/>
  </vehicle>
  <vehicle id="138" type="t138" depart="278.0" departLane="0" departPos="4.63" departSpeed="12.02" arrivalPos="83.74" insertionChecks="none" speedFactor="1.129">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="139" type="t139" depart="281.2" departLane="0" departPos="4.61" departSpeed="10.53" arrivalPos="2.51" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028"/>
  </vehicle>
  <vehicle id="140" type="t140" depart="281.9" departLane="0" departPos="3.90" departSpeed="9.66" arrivalPos="50.44" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="141" type="t141" depart="283.3" departLane="0" departPos="4.36" departSpeed="9.65" arrivalPos="5.03" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023"/>
  </vehicle>
  <vehicle id="142" type="t142" depart="283.4" departLane="0" departPos="3.92" departSpeed="10.59" arrivalPos="46.83" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="143" type="t143" depart="284.0" departLane="0" departPos="3.88" departSpeed="10.06" arrivalPos="11.70" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007"/>
  </vehicle>
  <vehicle id="144" type="t144" depart="286.7" departLane="0" departPos="4.55" departSpeed="10.71" arrivalPos="4.78" insertionChecks="none" speedFactor="1.006">
    <route edges="30024 30025 30031 30004 30005"/>
  </vehicle>
  <vehicle id="145" type="t145" depart="287.3" departLane="0" departPos="3.79" departSpeed="10.49" arrivalPos="84.61" insertionChecks="none" speedFactor="1.000">
    <route edges="30000"/>
  </vehicle>
  <vehicle id="146" type="t146" depart="290.6" departLane="0" departPos="4.76" departSpeed="10.96" arrivalPos="4.20" insertionChecks="none" speedFactor="1.029">
    <route edges="30008 30009 30015"/>
  </vehicle>
  <vehicle id="147" type="t147" depart="292.2" departLane="0" departPos="4.13" departSpeed="10.89" arrivalPos="81.22" insertionChecks="none" speedFactor="1.023">
    <route edges="30024"/>
  </vehicle>
  <vehicle id="148" type="t148" depart="293.5" departLane="0" departPos="4.18" departSpeed="11.69" arrivalPos="75.37" insertionChecks="none" speedFactor="1.098">
    <route edges="30016"/>
  </vehicle>
  <vehicle id="149" type="t149" depart="295.4" departLane="0" departPos="4.52" departSpeed="9.46" arrivalPos="45.41" insertionChecks="none" speedFactor="1.000">
    <route edges="30024"/>
  </vehicle>
  <vehicle id="150" type="t150" depart="297.5" departLane="0" departPos="4.83" departSpeed="9.19" arrivalPos="25.33" insertionChecks="none" speedFactor="1.000">
    <route edges="30024"/>
  </vehicle>
  <vehicle id="151" type="t151" depart="297.7" departLane="0" departPos="4.63" departSpeed="10.51" arrivalPos="26.31" insertionChecks="none" speedFactor="1.000">
    <route edges="30008"/>
  </vehicle>
</routes>
