<?xml version='1.0' encoding='UTF-8'?>
<routes>
  <vType id="t1" length="4.58" width="1.86" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t2" length="4.29" width="1.77" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t3" length="4.88" width="1.85" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t4" length="4.55" width="1.82" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t5" length="4.88" width="2.00" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t6" length="4.74" width="1.88" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t7" length="4.31" width="1.77" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t8" length="4.20" width="1.75" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t9" length="5.02" width="1.92" maxSpeed="15.16" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t10" length="4.19" width="1.67" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t11" length="4.15" width="1.75" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t12" length="4.57" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t13" length="4.78" width="1.90" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t14" length="4.48" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t15" length="4.29" width="1.73" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t16" length="3.80" width="1.64" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t17" length="4.90" width="1.99" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t18" length="4.74" width="1.95" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t19" length="4.71" width="1.85" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t20" length="4.79" width="1.84" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t21" length="4.75" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t22" length="4.47" width="1.79" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t23" length="4.68" width="1.84" maxSpeed="15.08" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t24" length="4.99" width="1.95" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t25" length="5.06" width="1.98" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t26" length="5.01" width="1.95" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t27" length="4.59" width="1.79" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t28" length="4.22" width="1.67" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t29" length="4.90" width="1.93" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t30" length="4.78" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t31" length="4.59" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t32" length="4.23" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t33" length="4.87" width="1.89" maxSpeed="15.36" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t34" length="3.98" width="1.67" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t35" length="4.08" width="1.73" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t36" length="4.36" width="1.73" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t37" length="4.72" width="1.88" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t38" length="5.24" width="1.96" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t39" length="4.59" width="1.85" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t40" length="4.58" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t41" length="4.02" width="1.66" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t42" length="4.83" width="1.91" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t43" length="4.62" width="1.84" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t44" length="4.39" width="1.79" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t45" length="4.06" width="1.66" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t46" length="4.07" width="1.76" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t47" length="4.25" width="1.82" maxSpeed="15.07" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t48" length="4.88" width="1.92" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t49" length="4.88" width="1.89" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t50" length="4.24" width="1.75" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t51" length="4.33" width="1.74" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t52" length="5.08" width="1.91" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t53" length="4.78" width="1.86" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t54" length="4.31" width="1.76" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t55" length="4.65" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t56" length="3.97" width="1.62" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t57" length="4.34" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t58" length="4.72" width="1.72" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t59" length="4.73" width="1.92" maxSpeed="15.13" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t60" length="4.39" width="1.77" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t61" length="4.67" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t62" length="4.36" width="1.65" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t63" length="4.99" width="1.91" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t64" length="4.53" width="1.78" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t65" length="4.48" width="1.85" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t66" length="3.80" width="1.60" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t67" length="4.24" width="1.75" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t68" length="4.19" width="1.69" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t69" length="4.43" width="1.82" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t70" length="4.59" width="1.76" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t71" length="4.77" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t72" length="5.11" width="2.01" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t73" length="4.54" width="1.73" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t74" length="4.77" width="1.85" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t75" length="4.91" width="1.94" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t76" length="5.01" width="1.89" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t77" length="4.56" width="1.79" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t78" length="4.16" width="1.77" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t79" length="4.79" width="1.82" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t80" length="4.41" width="1.79" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t81" length="4.98" width="2.06" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t82" length="4.13" width="1.72" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t83" length="4.25" width="1.71" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t84" length="4.68" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t85" length="4.89" width="1.94" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t86" length="4.44" width="1.86" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t87" length="4.65" width="1.91" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t88" length="4.47" width="1.78" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t89" length="4.04" width="1.73" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t90" length="5.50" width="2.09" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t91" length="4.57" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t92" length="4.63" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t93" length="4.87" width="1.92" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t94" length="4.08" width="1.70" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t95" length="4.47" width="1.75" maxSpeed="16.06" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t96" length="4.14" width="1.71" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t97" length="4.27" width="1.85" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t98" length="4.84" width="1.86" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t99" length="5.10" width="2.04" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t100" length="4.93" width="1.85" maxSpeed="15.50" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t101" length="4.93" width="1.85" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t102" length="4.59" width="1.85" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t103" length="4.56" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t104" length="4.73" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t105" length="4.64" width="1.81" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t106" length="4.92" width="1.86" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t107" length="5.17" width="1.89" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t108" length="4.83" width="1.98" maxSpeed="15.08" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t109" length="4.71" width="1.84" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t110" length="4.81" width="1.92" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t111" length="4.44" width="1.78" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t112" length="4.86" width="1.85" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t113" length="4.70" width="1.92" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t114" length="5.04" width="1.91" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t115" length="4.67" width="1.78" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t116" length="4.26" width="1.70" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t117" length="4.33" width="1.78" maxSpeed="16.10" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t118" length="4.51" width="1.82" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t119" length="5.01" width="1.96" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t120" length="4.78" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t121" length="4.65" width="2.03" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t122" length="3.90" width="1.61" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t123" length="4.62" width="1.88" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t124" length="5.26" width="2.04" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t125" length="4.28" width="1.73" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t126" length="4.55" width="1.83" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t127" length="4.46" width="1.80" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t128" length="4.36" width="1.71" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t129" length="4.83" width="1.86" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t130" length="4.40" width="1.85" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t131" length="4.20" width="1.75" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t132" length="4.84" width="1.91" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t133" length="4.94" width="1.95" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t134" length="4.69" width="1.87" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t135" length="4.33" width="1.69" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t136" length="4.17" width="1.69" maxSpeed="15.39" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t137" length="4.96" width="1.93" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t138" length="4.73" width="1.94" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vType id="t139" length="5.10" width="1.90" maxSpeed="15.00" carFollowModel="IDM" accel="3.0" decel="2.5" tau="0.5" minGap="3.0" delta="4" emergencyDecel="9.0" sigma="0" speedFactor="1" vClass="passenger"/>
  <vehicle id="1" type="t1" depart="1.6" departLane="0" departPos="4.38" departSpeed="10.96" arrivalPos="83.52" insertionChecks="none" speedFactor="1.029">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="2" type="t2" depart="2.3" departLane="0" departPos="4.09" departSpeed="10.92" arrivalPos="84.23" insertionChecks="none" speedFactor="1.026">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="3" type="t3" depart="3.5" departLane="0" departPos="4.68" departSpeed="10.55" arrivalPos="83.81" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="4" type="t4" depart="3.6" departLane="0" departPos="4.35" departSpeed="10.79" arrivalPos="83.65" insertionChecks="none" speedFactor="1.013">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="5" type="t5" depart="5.6" departLane="0" departPos="4.68" departSpeed="11.63" arrivalPos="83.96" insertionChecks="none" speedFactor="1.149">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="6" type="t6" depart="6.5" departLane="0" departPos="4.54" departSpeed="11.64" arrivalPos="83.55" insertionChecks="none" speedFactor="1.093">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="7" type="t7" depart="8.1" departLane="0" departPos="4.11" departSpeed="10.99" arrivalPos="83.36" insertionChecks="none" speedFactor="1.032">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="8" type="t8" depart="10.0" departLane="0" departPos="4.00" departSpeed="10.67" arrivalPos="84.20" insertionChecks="none" speedFactor="1.002">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="9" type="t9" depart="12.8" departLane="0" departPos="4.82" departSpeed="12.63" arrivalPos="83.51" insertionChecks="none" speedFactor="1.186">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="10" type="t10" depart="13.4" departLane="0" departPos="3.99" departSpeed="10.42" arrivalPos="84.42" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="11" type="t11" depart="14.4" departLane="0" departPos="3.95" departSpeed="11.57" arrivalPos="84.47" insertionChecks="none" speedFactor="1.087">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="12" type="t12" depart="19.3" departLane="0" departPos="4.37" departSpeed="11.14" arrivalPos="84.25" insertionChecks="none" speedFactor="1.046">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="13" type="t13" depart="19.9" departLane="0" departPos="4.58" departSpeed="11.28" arrivalPos="83.47" insertionChecks="none" speedFactor="1.059">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="14" type="t14" depart="23.5" departLane="0" departPos="4.28" departSpeed="10.70" arrivalPos="84.09" insertionChecks="none" speedFactor="1.005">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="15" type="t15" depart="23.7" departLane="0" departPos="4.09" departSpeed="12.09" arrivalPos="83.44" insertionChecks="none" speedFactor="1.135">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="16" type="t16" depart="26.0" departLane="0" departPos="3.60" departSpeed="10.24" arrivalPos="84.06" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="17" type="t17" depart="27.3" departLane="0" departPos="4.70" departSpeed="10.79" arrivalPos="83.08" insertionChecks="none" speedFactor="1.013">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="18" type="t18" depart="28.3" departLane="0" departPos="4.54" departSpeed="10.29" arrivalPos="84.07" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="19" type="t19" depart="29.7" departLane="0" departPos="4.51" departSpeed="10.68" arrivalPos="83.52" insertionChecks="none" speedFactor="1.003">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="20" type="t20" depart="30.4" departLane="0" departPos="4.59" departSpeed="9.44" arrivalPos="83.11" insertionChecks="none" speedFactor="1.062">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="21" type="t21" depart="33.6" departLane="0" departPos="4.55" departSpeed="10.86" arrivalPos="83.87" insertionChecks="none" speedFactor="1.020">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="22" type="t22" depart="33.9" departLane="0" departPos="4.27" departSpeed="10.51" arrivalPos="83.60" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="23" type="t23" depart="36.6" departLane="0" departPos="4.48" departSpeed="12.57" arrivalPos="83.43" insertionChecks="none" speedFactor="1.180">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="24" type="t24" depart="40.2" departLane="0" departPos="4.79" departSpeed="10.50" arrivalPos="83.10" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="25" type="t25" depart="43.2" departLane="0" departPos="4.86" departSpeed="10.49" arrivalPos="83.50" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="26" type="t26" depart="47.4" departLane="0" departPos="4.81" departSpeed="9.06" arrivalPos="84.07" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="27" type="t27" depart="48.9" departLane="0" departPos="4.39" departSpeed="7.97" arrivalPos="83.37" insertionChecks="none" speedFactor="1.005">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="28" type="t28" depart="54.2" departLane="0" departPos="4.02" departSpeed="12.43" arrivalPos="83.90" insertionChecks="none" speedFactor="1.168">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="29" type="t29" depart="55.1" departLane="0" departPos="4.70" departSpeed="10.24" arrivalPos="83.43" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="30" type="t30" depart="55.5" departLane="0" departPos="4.58" departSpeed="10.39" arrivalPos="83.75" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="31" type="t31" depart="58.3" departLane="0" departPos="4.39" departSpeed="10.80" arrivalPos="84.22" insertionChecks="none" speedFactor="1.014">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="32" type="t32" depart="60.5" departLane="0" departPos="4.03" departSpeed="9.42" arrivalPos="84.02" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="33" type="t33" depart="61.4" departLane="0" departPos="4.67" departSpeed="12.80" arrivalPos="83.20" insertionChecks="none" speedFactor="1.202">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="34" type="t34" depart="63.7" departLane="0" departPos="3.78" departSpeed="10.99" arrivalPos="84.04" insertionChecks="none" speedFactor="1.052">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="35" type="t35" depart="63.9" departLane="0" departPos="3.88" departSpeed="11.20" arrivalPos="83.50" insertionChecks="none" speedFactor="1.052">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="36" type="t36" depart="64.1" departLane="0" departPos="4.16" departSpeed="11.49" arrivalPos="84.05" insertionChecks="none" speedFactor="1.079">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="37" type="t37" depart="67.2" departLane="0" departPos="4.52" departSpeed="10.91" arrivalPos="83.90" insertionChecks="none" speedFactor="1.025">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="38" type="t38" depart="68.5" departLane="0" departPos="5.04" departSpeed="11.93" arrivalPos="83.69" insertionChecks="none" speedFactor="1.120">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="39" type="t39" depart="75.6" departLane="0" departPos="4.39" departSpeed="10.96" arrivalPos="83.38" insertionChecks="none" speedFactor="1.029">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="40" type="t40" depart="81.9" departLane="0" departPos="4.38" departSpeed="11.69" arrivalPos="83.56" insertionChecks="none" speedFactor="1.098">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="41" type="t41" depart="82.4" departLane="0" departPos="3.82" departSpeed="10.86" arrivalPos="84.43" insertionChecks="none" speedFactor="1.020">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="42" type="t42" depart="82.7" departLane="0" departPos="4.63" departSpeed="10.49" arrivalPos="83.85" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="43" type="t43" depart="85.9" departLane="0" departPos="4.42" departSpeed="10.45" arrivalPos="84.07" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="44" type="t44" depart="86.5" departLane="0" departPos="4.19" departSpeed="10.30" arrivalPos="83.67" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="45" type="t45" depart="88.5" departLane="0" departPos="3.86" departSpeed="11.82" arrivalPos="84.11" insertionChecks="none" speedFactor="1.110">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="46" type="t46" depart="89.0" departLane="0" departPos="3.87" departSpeed="9.39" arrivalPos="84.35" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="47" type="t47" depart="91.2" departLane="0" departPos="4.05" departSpeed="12.56" arrivalPos="83.72" insertionChecks="none" speedFactor="1.179">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="48" type="t48" depart="92.5" departLane="0" departPos="4.68" departSpeed="11.07" arrivalPos="84.12" insertionChecks="none" speedFactor="1.040">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="49" type="t49" depart="97.6" departLane="0" departPos="4.68" departSpeed="11.52" arrivalPos="83.03" insertionChecks="none" speedFactor="1.082">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="50" type="t50" depart="102.4" departLane="0" departPos="4.04" departSpeed="10.23" arrivalPos="84.26" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="51" type="t51" depart="107.0" departLane="0" departPos="4.13" departSpeed="11.34" arrivalPos="84.22" insertionChecks="none" speedFactor="1.065">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="52" type="t52" depart="108.4" departLane="0" departPos="4.88" departSpeed="11.73" arrivalPos="83.32" insertionChecks="none" speedFactor="1.101">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="53" type="t53" depart="108.5" departLane="0" departPos="4.58" departSpeed="11.60" arrivalPos="84.02" insertionChecks="none" speedFactor="1.090">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="54" type="t54" depart="111.7" departLane="0" departPos="4.11" departSpeed="11.10" arrivalPos="83.75" insertionChecks="none" speedFactor="1.043">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="55" type="t55" depart="112.6" departLane="0" departPos="4.45" departSpeed="10.23" arrivalPos="83.97" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="56" type="t56" depart="115.9" departLane="0" departPos="3.77" departSpeed="12.07" arrivalPos="83.53" insertionChecks="none" speedFactor="1.134">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="57" type="t57" depart="116.2" departLane="0" departPos="4.14" departSpeed="10.52" arrivalPos="84.39" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="58" type="t58" depart="120.5" departLane="0" departPos="4.52" departSpeed="11.93" arrivalPos="83.63" insertionChecks="none" speedFactor="1.120">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="59" type="t59" depart="120.7" departLane="0" departPos="4.53" departSpeed="12.61" arrivalPos="83.26" insertionChecks="none" speedFactor="1.184">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="60" type="t60" depart="121.8" departLane="0" departPos="4.19" departSpeed="9.32" arrivalPos="83.55" insertionChecks="none" speedFactor="1.051">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="61" type="t61" depart="122.0" departLane="0" departPos="4.47" departSpeed="11.64" arrivalPos="84.00" insertionChecks="none" speedFactor="1.093">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="62" type="t62" depart="124.0" departLane="0" departPos="4.16" departSpeed="10.89" arrivalPos="84.14" insertionChecks="none" speedFactor="1.023">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="63" type="t63" depart="125.6" departLane="0" departPos="4.79" departSpeed="11.66" arrivalPos="83.47" insertionChecks="none" speedFactor="1.095">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="64" type="t64" depart="125.6" departLane="0" departPos="4.33" departSpeed="11.35" arrivalPos="83.62" insertionChecks="none" speedFactor="1.066">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="65" type="t65" depart="126.5" departLane="0" departPos="4.28" departSpeed="11.82" arrivalPos="84.18" insertionChecks="none" speedFactor="1.110">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="66" type="t66" depart="127.2" departLane="0" departPos="3.60" departSpeed="9.45" arrivalPos="84.07" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="67" type="t67" depart="128.0" departLane="0" departPos="4.04" departSpeed="12.40" arrivalPos="83.99" insertionChecks="none" speedFactor="1.164">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="68" type="t68" depart="134.3" departLane="0" departPos="3.99" departSpeed="12.15" arrivalPos="84.23" insertionChecks="none" speedFactor="1.141">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="69" type="t69" depart="135.1" departLane="0" departPos="4.23" departSpeed="10.29" arrivalPos="83.66" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="70" type="t70" depart="137.8" departLane="0" departPos="4.39" departSpeed="12.02" arrivalPos="83.74" insertionChecks="none" speedFactor="1.129">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="71" type="t71" depart="140.8" departLane="0" departPos="4.57" departSpeed="10.06" arrivalPos="83.25" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="72" type="t72" depart="141.7" departLane="0" departPos="4.91" departSpeed="11.65" arrivalPos="83.21" insertionChecks="none" speedFactor="1.094">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="73" type="t73" depart="144.8" departLane="0" departPos="4.34" departSpeed="12.03" arrivalPos="83.99" insertionChecks="none" speedFactor="1.130">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="74" type="t74" depart="147.8" departLane="0" departPos="4.57" departSpeed="11.36" arrivalPos="83.99" insertionChecks="none" speedFactor="1.067">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="75" type="t75" depart="150.5" departLane="0" departPos="4.71" departSpeed="8.94" arrivalPos="83.83" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="76" type="t76" depart="152.7" departLane="0" departPos="4.81" departSpeed="8.26" arrivalPos="83.88" insertionChecks="none" speedFactor="1.126">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="77" type="t77" depart="154.9" departLane="0" departPos="4.36" departSpeed="10.57" arrivalPos="84.25" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="78" type="t78" depart="156.2" departLane="0" departPos="3.96" departSpeed="11.29" arrivalPos="83.50" insertionChecks="none" speedFactor="1.060">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="79" type="t79" depart="156.8" departLane="0" departPos="4.59" departSpeed="10.00" arrivalPos="83.23" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="80" type="t80" depart="159.3" departLane="0" departPos="4.21" departSpeed="10.48" arrivalPos="84.00" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="81" type="t81" depart="160.4" departLane="0" departPos="4.78" departSpeed="10.36" arrivalPos="83.99" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="82" type="t82" depart="164.8" departLane="0" departPos="3.93" departSpeed="11.90" arrivalPos="83.72" insertionChecks="none" speedFactor="1.117">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="83" type="t83" depart="168.3" departLane="0" departPos="4.05" departSpeed="10.40" arrivalPos="83.81" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="84" type="t84" depart="168.7" departLane="0" departPos="4.48" departSpeed="10.93" arrivalPos="83.20" insertionChecks="none" speedFactor="1.027">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="85" type="t85" depart="170.3" departLane="0" departPos="4.69" departSpeed="10.33" arrivalPos="83.84" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="86" type="t86" depart="170.3" departLane="0" departPos="4.24" departSpeed="10.77" arrivalPos="83.71" insertionChecks="none" speedFactor="1.011">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="87" type="t87" depart="171.8" departLane="0" departPos="4.45" departSpeed="9.32" arrivalPos="83.85" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="88" type="t88" depart="171.8" departLane="0" departPos="4.27" departSpeed="10.34" arrivalPos="83.67" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="89" type="t89" depart="173.6" departLane="0" departPos="3.84" departSpeed="9.90" arrivalPos="84.27" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="90" type="t90" depart="174.6" departLane="0" departPos="5.30" departSpeed="9.40" arrivalPos="83.75" insertionChecks="none" speedFactor="1.150">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="91" type="t91" depart="179.4" departLane="0" departPos="4.37" departSpeed="11.44" arrivalPos="83.49" insertionChecks="none" speedFactor="1.074">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="92" type="t92" depart="179.9" departLane="0" departPos="4.43" departSpeed="11.93" arrivalPos="83.79" insertionChecks="none" speedFactor="1.120">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="93" type="t93" depart="184.8" departLane="0" departPos="4.67" departSpeed="11.39" arrivalPos="84.09" insertionChecks="none" speedFactor="1.070">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="94" type="t94" depart="186.6" departLane="0" departPos="3.88" departSpeed="11.08" arrivalPos="83.74" insertionChecks="none" speedFactor="1.041">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="95" type="t95" depart="191.5" departLane="0" departPos="4.27" departSpeed="13.38" arrivalPos="83.68" insertionChecks="none" speedFactor="1.257">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="96" type="t96" depart="191.8" departLane="0" departPos="3.94" departSpeed="11.91" arrivalPos="83.35" insertionChecks="none" speedFactor="1.118">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="97" type="t97" depart="196.5" departLane="0" departPos="4.07" departSpeed="11.76" arrivalPos="83.59" insertionChecks="none" speedFactor="1.105">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="98" type="t98" depart="197.9" departLane="0" departPos="4.64" departSpeed="12.28" arrivalPos="83.37" insertionChecks="none" speedFactor="1.153">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="99" type="t99" depart="200.1" departLane="0" departPos="4.90" departSpeed="10.35" arrivalPos="83.72" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="100" type="t100" depart="204.1" departLane="0" departPos="4.73" departSpeed="12.91" arrivalPos="83.82" insertionChecks="none" speedFactor="1.213">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="101" type="t101" depart="204.6" departLane="0" departPos="4.73" departSpeed="11.37" arrivalPos="83.78" insertionChecks="none" speedFactor="1.068">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="102" type="t102" depart="204.9" departLane="0" departPos="4.39" departSpeed="11.39" arrivalPos="83.89" insertionChecks="none" speedFactor="1.070">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="103" type="t103" depart="207.7" departLane="0" departPos="4.36" departSpeed="10.49" arrivalPos="83.51" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="104" type="t104" depart="212.8" departLane="0" departPos="4.53" departSpeed="11.75" arrivalPos="83.56" insertionChecks="none" speedFactor="1.104">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="105" type="t105" depart="214.5" departLane="0" departPos="4.44" departSpeed="9.88" arrivalPos="83.31" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="106" type="t106" depart="216.5" departLane="0" departPos="4.72" departSpeed="11.18" arrivalPos="83.10" insertionChecks="none" speedFactor="1.064">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="107" type="t107" depart="217.0" departLane="0" departPos="4.97" departSpeed="9.49" arrivalPos="83.94" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="108" type="t108" depart="220.9" departLane="0" departPos="4.63" departSpeed="12.57" arrivalPos="83.38" insertionChecks="none" speedFactor="1.180">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="109" type="t109" depart="222.6" departLane="0" departPos="4.51" departSpeed="10.34" arrivalPos="83.94" insertionChecks="none" speedFactor="1.038">
    <route edges="30008 30009 30015 30018 30019"/>
  </vehicle>
  <vehicle id="110" type="t110" depart="227.5" departLane="0" departPos="4.61" departSpeed="9.64" arrivalPos="83.67" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="111" type="t111" depart="233.5" departLane="0" departPos="4.24" departSpeed="10.65" arrivalPos="83.90" insertionChecks="none" speedFactor="1.001">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="112" type="t112" depart="236.9" departLane="0" departPos="4.66" departSpeed="10.68" arrivalPos="83.95" insertionChecks="none" speedFactor="1.003">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="113" type="t113" depart="238.0" departLane="0" departPos="4.50" departSpeed="10.54" arrivalPos="83.55" insertionChecks="none" speedFactor="1.000">
    <route edges="30024 30025 30031 30002 30003"/>
  </vehicle>
  <vehicle id="114" type="t114" depart="240.4" departLane="0" departPos="4.84" departSpeed="10.65" arrivalPos="83.70" insertionChecks="none" speedFactor="1.001">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="115" type="t115" depart="241.6" departLane="0" departPos="4.47" departSpeed="8.02" arrivalPos="83.95" insertionChecks="none" speedFactor="1.084">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="116" type="t116" depart="243.1" departLane="0" departPos="4.06" departSpeed="11.48" arrivalPos="83.52" insertionChecks="none" speedFactor="1.078">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="117" type="t117" depart="243.4" departLane="0" departPos="4.13" departSpeed="13.42" arrivalPos="83.90" insertionChecks="none" speedFactor="1.260">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="118" type="t118" depart="246.7" departLane="0" departPos="4.31" departSpeed="11.53" arrivalPos="83.96" insertionChecks="none" speedFactor="1.083">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="119" type="t119" depart="248.2" departLane="0" departPos="4.81" departSpeed="11.47" arrivalPos="83.29" insertionChecks="none" speedFactor="1.077">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="120" type="t120" depart="248.9" departLane="0" departPos="4.58" departSpeed="10.74" arrivalPos="83.35" insertionChecks="none" speedFactor="1.045">
    <route edges="30024 30025 30031 30004 30005 30006 30007 30010 30011"/>
  </vehicle>
  <vehicle id="121" type="t121" depart="254.9" departLane="0" departPos="4.45" departSpeed="11.22" arrivalPos="83.28" insertionChecks="none" speedFactor="1.054">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="122" type="t122" depart="255.1" departLane="0" departPos="3.70" departSpeed="12.26" arrivalPos="83.52" insertionChecks="none" speedFactor="1.152">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="123" type="t123" depart="255.9" departLane="0" departPos="4.42" departSpeed="10.24" arrivalPos="83.82" insertionChecks="none" speedFactor="1.000">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="124" type="t124" depart="258.7" departLane="0" departPos="5.06" departSpeed="12.07" arrivalPos="0.00" insertionChecks="none" speedFactor="1.134">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30004 30005 30006 30007 30012 30013 30014 30015"/>
  </vehicle>
  <vehicle id="125" type="t125" depart="263.9" departLane="0" departPos="4.08" departSpeed="11.28" arrivalPos="84.16" insertionChecks="none" speedFactor="1.059">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="126" type="t126" depart="264.2" departLane="0" departPos="4.35" departSpeed="9.82" arrivalPos="30.01" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="127" type="t127" depart="269.7" departLane="0" departPos="4.26" departSpeed="10.58" arrivalPos="84.29" insertionChecks="none" speedFactor="1.000">
    <route edges="30008 30009 30015 30020 30021 30022 30023 30026 30027"/>
  </vehicle>
  <vehicle id="128" type="t128" depart="269.8" departLane="0" departPos="4.16" departSpeed="11.48" arrivalPos="83.89" insertionChecks="none" speedFactor="1.078">
    <route edges="30000 30001 30007 30010 30011"/>
  </vehicle>
  <vehicle id="129" type="t129" depart="270.9" departLane="0" departPos="4.63" departSpeed="9.30" arrivalPos="8.55" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031 30002 30003"/>
  </vehicle>
  <vehicle id="130" type="t130" depart="272.2" departLane="0" departPos="4.20" departSpeed="11.71" arrivalPos="83.55" insertionChecks="none" speedFactor="1.099">
    <route edges="30000 30001 30007 30012 30013 30014 30015 30018 30019"/>
  </vehicle>
  <vehicle id="131" type="t131" depart="274.2" departLane="0" departPos="4.00" departSpeed="11.34" arrivalPos="50.67" insertionChecks="none" speedFactor="1.065">
    <route edges="30016 30017 30023 30026 30027"/>
  </vehicle>
  <vehicle id="132" type="t132" depart="276.0" departLane="0" departPos="4.64" departSpeed="9.92" arrivalPos="6.91" insertionChecks="none" speedFactor="1.000">
    <route edges="30016 30017 30023 30028 30029 30030 30031"/>
  </vehicle>
  <vehicle id="133" type="t133" depart="280.1" departLane="0" departPos="4.74" departSpeed="11.60" arrivalPos="2.98" insertionChecks="none" speedFactor="1.090">
    <route edges="30016 30017 30023 30028 30029"/>
  </vehicle>
  <vehicle id="134" type="t134" depart="284.3" departLane="0" departPos="4.49" departSpeed="10.32" arrivalPos="84.27" insertionChecks="none" speedFactor="1.000">
    <route edges="30024"/>
  </vehicle>
  <vehicle id="135" type="t135" depart="287.8" departLane="0" departPos="4.13" departSpeed="11.06" arrivalPos="2.52" insertionChecks="none" speedFactor="1.038">
    <route edges="30008 30009 30015 30020 30021"/>
  </vehicle>
  <vehicle id="136" type="t136" depart="289.3" departLane="0" departPos="3.97" departSpeed="12.82" arrivalPos="84.53" insertionChecks="none" speedFactor="1.204">
    <route edges="30016"/>
  </vehicle>
  <vehicle id="137" type="t137" depart="291.9" departLane="0" departPos="4.76" departSpeed="12.34" arrivalPos="72.99" insertionChecks="none" speedFactor="1.159">
    <route edges="30024"/>
  </vehicle>
  <vehicle id="138" type="t138" depart="293.8" departLane="0" departPos="4.53" departSpeed="10.90" arrivalPos="69.20" insertionChecks="none" speedFactor="1.024">
    <route edges="30000"/>
  </vehicle>
  <vehicle id="139" type="t139" depart="296.8" departLane="0" departPos="4.90" departSpeed="12.15" arrivalPos="41.17" insertionChecks="none" speedFactor="1.141">
    <route edges="30008"/>
  </vehicle>
</routes>
