format: pipetool/scene-1
name: room_0071
cell: 0.1
room: [5.8, 10.0, 3.6]
supports: [column, beam, wall]
obstacles:
- kind: column
  min: [0.0, 0.0, 0.0]
  max: [0.5, 0.5, 3.6]
- kind: column
  min: [0.0, 9.5, 0.0]
  max: [0.5, 10.0, 3.6]
- kind: column
  min: [0.0, 4.9, 0.0]
  max: [0.5, 5.4, 3.6]
- kind: column
  min: [5.3, 0.0, 0.0]
  max: [5.8, 0.5, 3.6]
- kind: column
  min: [5.3, 9.5, 0.0]
  max: [5.8, 10.0, 3.6]
- kind: column
  min: [5.3, 4.9, 0.0]
  max: [5.8, 5.4, 3.6]
- kind: beam
  min: [0.0, 0.0, 2.9]
  max: [5.8, 0.4, 3.6]
  role: main
- kind: beam
  min: [0.0, 9.6, 2.9]
  max: [5.8, 10.0, 3.6]
  role: main
- kind: beam
  min: [0.0, 0.0, 2.9]
  max: [0.4, 10.0, 3.6]
  role: main
- kind: beam
  min: [5.4, 0.0, 2.9]
  max: [5.8, 10.0, 3.6]
  role: main
- kind: beam
  min: [0.0, 4.9, 2.9]
  max: [5.8, 5.3, 3.6]
  role: main
- kind: beam
  min: [2.6, 0.0, 3.3]
  max: [2.9, 10.0, 3.6]
  role: secondary
pipes:
- id: p1
  start: [0.85, 10.0, 1.75]
  end: [3.55, 0.0, 1.25]
  diameter: 0.1
